import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  beltHomotopy,
  fromAxisAngle,
  fromPolar,
  length,
  neg,
  type Quat,
  rotationBallPoint,
  sub,
  toMatrix3,
  vec3,
} from '../../src/quaternion';
import { PROPERTY_RUNS, unitQuat, unitVec3 } from '../arbitraries';

const norm = (q: Quat) => Math.hypot(q.w, q.x, q.y, q.z);
const distance = (a: Quat, b: Quat) => Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
const s01 = fc.double({ min: 0, max: 1, noNaN: true });
const t02pi = fc.double({ min: 0, max: 2 * Math.PI, noNaN: true });

describe('the double cover', () => {
  it('q and −q give one rotation matrix', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const a = toMatrix3(q);
        const b = toMatrix3(neg(q));
        const differences = a.flat().map((x, k) => Math.abs(x - (b.flat()[k] ?? Number.NaN)));
        expect(Math.max(...differences)).toBeLessThan(1e-15);
      }),
      PROPERTY_RUNS,
    );
  });

  it('puts the rotation by α about n at (α/π) n of the ball, the same for q and −q', () => {
    fc.assert(
      fc.property(
        unitVec3,
        fc.double({ min: 1e-3, max: Math.PI - 1e-3, noNaN: true }),
        (n, alpha) => {
          const q = fromAxisAngle(n, alpha);
          const expected = vec3(
            (alpha / Math.PI) * n.x,
            (alpha / Math.PI) * n.y,
            (alpha / Math.PI) * n.z,
          );
          expect(length(sub(rotationBallPoint(q), expected))).toBeLessThan(1e-12);
          expect(length(sub(rotationBallPoint(neg(q)), expected))).toBeLessThan(1e-12);
        },
      ),
      PROPERTY_RUNS,
    );
    expect(rotationBallPoint(neg(fromPolar(vec3(0, 0, 1), 0)))).toEqual(vec3(0, 0, 0));
    // A half turn sits on the surface.
    expect(length(rotationBallPoint(fromAxisAngle(vec3(0, 1, 0), Math.PI)))).toBeCloseTo(1, 12);
  });
});

describe('the belt trick’s homotopy H(s, t)', () => {
  it('is a unit quaternion everywhere on [0, 1] × [0, 2π]', () => {
    fc.assert(
      fc.property(s01, t02pi, (s, t) => {
        expect(Math.abs(norm(beltHomotopy(s, t)) - 1)).toBeLessThan(1e-15);
      }),
      PROPERTY_RUNS,
    );
  });

  it('is 1 at the wall, the object’s turn cos t + k sin t at the end, and 1 at t = 0 and 2π', () => {
    fc.assert(
      fc.property(s01, t02pi, (s, t) => {
        expect(distance(beltHomotopy(0, t), fromPolar(vec3(0, 0, 1), 0))).toBeLessThan(1e-15);
        expect(distance(beltHomotopy(1, t), fromPolar(vec3(0, 0, 1), t))).toBeLessThan(1e-15);
        expect(distance(beltHomotopy(s, 0), fromPolar(vec3(0, 0, 1), 0))).toBeLessThan(1e-15);
        expect(distance(beltHomotopy(s, 2 * Math.PI), fromPolar(vec3(0, 0, 1), 0))).toBeLessThan(
          1e-15,
        );
      }),
      PROPERTY_RUNS,
    );
  });

  it('is continuous: a small step in s or t moves it by at most a proportional amount', () => {
    // Its partial derivatives are bounded by 2 (|∂H/∂s| ≤ π/2·2, |∂H/∂t| ≤ 1), so a step h
    // moves it by no more than 4h.
    fc.assert(
      fc.property(s01, t02pi, fc.double({ min: 1e-9, max: 1e-3, noNaN: true }), (s, t, h) => {
        const here = beltHomotopy(s, t);
        expect(distance(here, beltHomotopy(Math.min(1, s + h), t))).toBeLessThanOrEqual(4 * h);
        expect(distance(here, beltHomotopy(s, t + h))).toBeLessThanOrEqual(4 * h);
      }),
      PROPERTY_RUNS,
    );
  });
});
