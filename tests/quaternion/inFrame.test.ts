import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  derive,
  fromAxisAngle,
  fromPolar,
  IDENTITY,
  inFrame,
  mul,
  rotate,
  vec3,
  vectorPart,
  Z_AXIS,
} from '../../src/quaternion';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const state = fc.record({ n: unitVec3, phi: angle, m: unitVec3, theta: angle });
const rotation = fc.tuple(unitVec3, angle).map(([axis, a]) => fromAxisAngle(axis, a));

describe('inFrame(d, R): q, p and qp seen in the frame turned by R', () => {
  it('keeps each scalar part and turns each vector part by R', () => {
    fc.assert(
      fc.property(state, rotation, (s, r) => {
        const d = derive(s);
        const f = inFrame(d, r);
        for (const id of ['q', 'p', 'qp'] as const) {
          expect(f[id].w).toBe(d[id].w);
          expect(vectorPart(f[id])).toBeVec3CloseTo(rotate(r, vectorPart(d[id])), 1e-12);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps the product: the turned qp is the product of the turned q and p (6.15)', () => {
    fc.assert(
      fc.property(state, rotation, (s, r) => {
        const f = inFrame(derive(s), r);
        expect(f.qp).toEqualQuat(mul(f.q, f.p), 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('puts q on +z as e^{kφ} in q’s special frame (6.16)', () => {
    fc.assert(
      fc.property(state, (s) => {
        const d = derive(s);
        expect(inFrame(d, d.qFrame.rotation).q).toEqualQuat(fromPolar(Z_AXIS, s.phi), 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('changes nothing in the world frame', () => {
    const d = derive({ n: vec3(-1, 1, 1), phi: 0.7, m: vec3(1, 2, 3), theta: 1 });
    const f = inFrame(d, IDENTITY);
    expect(f.q).toEqualQuat(d.q, 0);
    expect(f.p).toEqualQuat(d.p, 0);
    expect(f.qp).toEqualQuat(d.qp, 0);
  });
});
