import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  add,
  conj,
  cross,
  dot,
  dotQuat,
  fromScalarVector,
  fromVector,
  IDENTITY,
  inv,
  mul,
  neg,
  norm,
  normalize,
  normSquared,
  type Quat,
  quat,
  quatCloseTo,
  sameRotation,
  scale,
  scaleQuat,
  vec3,
  vectorPart,
} from '../../src/quaternion';
import { anyQuat, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitQuat } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

const ONE = quat(1, 0, 0, 0);
const I = quat(0, 1, 0, 0);
const J = quat(0, 0, 1, 0);
const K = quat(0, 0, 0, 1);

/** Rounding of a few chained products grows with the size of the factors. */
const productTolerance = (...factors: Quat[]) =>
  1e-14 * factors.reduce((size, q) => size * norm(q), 1) + 1e-15;

/** (5.2): uv = u₀v₀ − (u, v) + u₀v + v₀u + [u, v], written with vector operations. */
function productByFormula(u: Quat, v: Quat): Quat {
  const uv = vectorPart(u);
  const vv = vectorPart(v);
  const vector = add(add(scale(vv, u.w), scale(uv, v.w)), cross(uv, vv));
  return fromScalarVector(u.w * v.w - dot(uv, vv), vector);
}

describe('building quaternions', () => {
  it('quat stores the scalar part first', () => {
    expect(quat(1, 2, 3, 4)).toEqual({ w: 1, x: 2, y: 3, z: 4 });
  });

  it('IDENTITY is the frozen quaternion 1', () => {
    expect(IDENTITY).toEqual(ONE);
    expect(Object.isFrozen(IDENTITY)).toBe(true);
  });

  it('fromVector makes a pure quaternion and vectorPart takes it back', () => {
    expect(fromVector(vec3(2, 3, 4))).toEqual({ w: 0, x: 2, y: 3, z: 4 });
    expect(vectorPart(quat(1, 2, 3, 4))).toEqual({ x: 2, y: 3, z: 4 });
  });

  it('fromScalarVector puts s in w and v in x, y, z (5.1)', () => {
    expect(fromScalarVector(5, vec3(6, 7, 8))).toEqual({ w: 5, x: 6, y: 7, z: 8 });
  });
});

describe('mul: the Hamilton product', () => {
  it.each([
    ['i·j = k', I, J, K],
    ['j·k = i', J, K, I],
    ['k·i = j', K, I, J],
    ['j·i = −k', J, I, neg(K)],
    ['k·j = −i', K, J, neg(I)],
    ['i·k = −j', I, K, neg(J)],
    ['i² = −1', I, I, neg(ONE)],
    ['j² = −1', J, J, neg(ONE)],
    ['k² = −1', K, K, neg(ONE)],
    ['1·i = i', ONE, I, I],
    ['k·1 = k', K, ONE, K],
  ])('%s', (_name, a, b, expected) => {
    expect(mul(a, b)).toEqualQuat(expected, 0);
  });

  it('multiplies (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) into −60 + 12i + 30j + 24k', () => {
    expect(mul(quat(1, 2, 3, 4), quat(5, 6, 7, 8))).toEqualQuat(quat(-60, 12, 30, 24), 0);
  });

  it('is not commutative', () => {
    expect(mul(I, J)).not.toEqualQuat(mul(J, I));
  });

  it('agrees with the scalar–vector formula (5.2)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        expect(mul(a, b)).toEqualQuat(productByFormula(a, b), productTolerance(a, b));
      }),
      PROPERTY_RUNS,
    );
  });

  it('is safe when both arguments are the same object: q·q = w² − |v|² + 2w v', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const v = vectorPart(q);
        const expected = fromScalarVector(q.w * q.w - dot(v, v), scale(v, 2 * q.w));
        expect(mul(q, q)).toEqualQuat(expected, productTolerance(q, q));
      }),
      PROPERTY_RUNS,
    );
  });

  it('multiplies norms: |ab| = |a||b|', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        const expected = norm(a) * norm(b);
        expect(Math.abs(norm(mul(a, b)) - expected)).toBeLessThanOrEqual(1e-14 * expected);
      }),
      PROPERTY_RUNS,
    );
  });

  it('is associative: (ab)c = a(bc) (4.1.11)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, anyQuat, (a, b, c) => {
        expect(mul(mul(a, b), c)).toEqualQuat(mul(a, mul(b, c)), productTolerance(a, b, c));
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('conj, neg, scaleQuat, dotQuat, normSquared and norm', () => {
  it('conj negates the vector part (5.3) and neg negates everything', () => {
    expect(conj(quat(1, 2, -3, 4))).toEqual({ w: 1, x: -2, y: 3, z: -4 });
    expect(neg(quat(1, 2, -3, 4))).toEqual({ w: -1, x: -2, y: 3, z: -4 });
  });

  it('conj reverses products: conj(ab) = conj(b) conj(a)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        expect(conj(mul(a, b))).toEqualQuat(mul(conj(b), conj(a)), productTolerance(a, b));
      }),
      PROPERTY_RUNS,
    );
  });

  it('q q̄ = q̄ q = |q|² (5.4)', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const expected = quat(normSquared(q), 0, 0, 0);
        expect(mul(q, conj(q))).toEqualQuat(expected, productTolerance(q, q));
        expect(mul(conj(q), q)).toEqualQuat(expected, productTolerance(q, q));
      }),
      PROPERTY_RUNS,
    );
  });

  it('scaleQuat multiplies every component', () => {
    expect(scaleQuat(quat(1, -2, 3, -4), -0.5)).toEqual({ w: -0.5, x: 1, y: -1.5, z: 2 });
  });

  it('dotQuat is the 4D scalar product', () => {
    expect(dotQuat(quat(1, 2, 3, 4), quat(5, 6, 7, 8))).toBe(70);
  });

  it('normSquared and norm of 1 + 2i + 3j + 4k are 30 and √30', () => {
    expect(normSquared(quat(1, 2, 3, 4))).toBe(30);
    expect(norm(quat(1, 2, 3, 4))).toBeCloseTo(Math.sqrt(30), 14);
  });

  it('norm does not overflow for huge components', () => {
    expect(norm(quat(3e200, 0, 4e200, 0)) / 5e200).toBeCloseTo(1, 14);
  });
});

describe('normalize', () => {
  it('gives a unit quaternion in the same direction', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const u = normalize(q);
        expect(Math.abs(norm(u) - 1)).toBeLessThanOrEqual(1e-15);
        expect(scaleQuat(u, norm(q))).toEqualQuat(q, 1e-14 * norm(q));
      }),
      PROPERTY_RUNS,
    );
  });

  it('throws a RangeError that names the problem for the zero quaternion', () => {
    expect(() => normalize(quat(0, 0, 0, 0))).toThrow(RangeError);
    expect(() => normalize(quat(0, 0, 0, 0))).toThrow(
      'Cannot normalize the quaternion (0, 0, 0, 0): its norm is 0',
    );
  });

  it('throws a RangeError for non-finite quaternions', () => {
    expect(() => normalize(quat(Number.NaN, 0, 0, 0))).toThrow(RangeError);
    expect(() => normalize(quat(Number.POSITIVE_INFINITY, 0, 0, 0))).toThrow(RangeError);
  });
});

describe('inv', () => {
  it('q q⁻¹ = 1 and q⁻¹ q = 1 for any non-zero q (5.6)', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        expect(mul(q, inv(q))).toEqualQuat(ONE, 1e-14);
        expect(mul(inv(q), q)).toEqualQuat(ONE, 1e-14);
      }),
      PROPERTY_RUNS,
    );
  });

  it('is the conjugate for a unit quaternion', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(inv(q)).toEqualQuat(conj(q), 1e-15);
      }),
      PROPERTY_RUNS,
    );
  });

  it('knows simple inverses: 1/2 = 0.5 and i⁻¹ = −i', () => {
    expect(inv(quat(2, 0, 0, 0))).toEqualQuat(quat(0.5, 0, 0, 0), 0);
    expect(inv(I)).toEqualQuat(neg(I), 0);
  });

  it('stays finite and correct for tiny and huge norms', () => {
    const tiny = inv(quat(1e-200, 0, 0, 0));
    expect(tiny.w / 1e200).toBeCloseTo(1, 12);
    expect(inv(quat(0, 3e-170, 0, 4e-170))).toEqualQuat(quat(0, -1.2e169, 0, -1.6e169), 1e156);
    const huge = inv(quat(1e200, 0, 0, 0));
    expect(huge.w / 1e-200).toBeCloseTo(1, 12);
  });

  it('throws a RangeError that names the problem for the zero quaternion', () => {
    expect(() => inv(quat(0, 0, 0, 0))).toThrow(RangeError);
    expect(() => inv(quat(0, 0, 0, 0))).toThrow(
      'Cannot invert the quaternion (0, 0, 0, 0): its norm is 0',
    );
  });
});

describe('quatCloseTo and sameRotation', () => {
  it('quatCloseTo compares components within the tolerance, sign included', () => {
    expect(quatCloseTo(quat(1, 0, 0, 0), quat(1 + 1e-10, 0, 0, 0))).toBe(true);
    expect(quatCloseTo(quat(1, 0, 0, 0), quat(1, 1e-8, 0, 0))).toBe(false);
    expect(quatCloseTo(quat(1, 0, 0, 0), quat(1, 1e-8, 0, 0), 1e-7)).toBe(true);
    expect(quatCloseTo(I, neg(I))).toBe(false);
  });

  it('sameRotation treats q and −q as one rotation, but not q and q̄', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(sameRotation(q, neg(q))).toBe(true);
        expect(sameRotation(q, q)).toBe(true);
      }),
      PROPERTY_RUNS,
    );
    expect(sameRotation(quat(0.6, 0.8, 0, 0), quat(0.6, -0.8, 0, 0))).toBe(false);
  });
});
