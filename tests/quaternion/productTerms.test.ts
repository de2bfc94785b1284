import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { mul, productTerms, quat, vec3 } from '../../src/quaternion';
import { anyQuat, PROPERTY_RUNS } from '../arbitraries';

describe('productTerms: uv = u₀v₀ − (u, v) + u₀v + v₀u + [u, v] (5.2)', () => {
  it('splits (1 + 2i)(3 + 4j) into its five terms', () => {
    const t = productTerms(quat(1, 2, 0, 0), quat(3, 0, 4, 0));
    expect(t.u0v0).toBe(3);
    expect(t.minusDot).toBe(-0);
    expect(t.u0v).toBeVec3CloseTo(vec3(0, 4, 0), 0);
    expect(t.v0u).toBeVec3CloseTo(vec3(6, 0, 0), 0);
    expect(t.cross).toBeVec3CloseTo(vec3(0, 0, 8), 0);
    expect(t.sum).toEqualQuat(quat(3, 6, 4, 8), 0);
  });

  it('sums to the Hamilton product for any u and v', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (u, v) => {
        expect(productTerms(u, v).sum).toEqualQuat(mul(u, v), 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('for pure quaternions leaves −(u, v) + [u, v] (5.7)', () => {
    const t = productTerms(quat(0, 1, 2, 3), quat(0, -2, 0, 1));
    expect(t.u0v0).toBe(0);
    expect(t.u0v).toBeVec3CloseTo(vec3(0, 0, 0), 0);
    expect(t.v0u).toBeVec3CloseTo(vec3(0, 0, 0), 0);
    expect(t.sum).toEqualQuat(quat(-1, 2, -7, 4), 0);
  });

  it('changes only the sign of [u, v] when the factors swap', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (u, v) => {
        const a = productTerms(u, v);
        const b = productTerms(v, u);
        expect(b.cross).toBeVec3CloseTo(vec3(-a.cross.x, -a.cross.y, -a.cross.z), 1e-12);
        expect(b.u0v).toBeVec3CloseTo(a.v0u, 0);
        expect(b.minusDot).toBe(a.minusDot);
      }),
      PROPERTY_RUNS,
    );
  });
});
