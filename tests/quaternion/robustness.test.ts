import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  derive,
  distanceToAxis,
  fromAxisAngle,
  fromPolar,
  mul,
  norm,
  normalize,
  normalizeVec3,
  rotate,
  specialFrame,
  toAxisAngle,
  vec3,
  vectorPart,
} from '../../src/quaternion';
import { unitVec3 } from '../arbitraries';

const RUNS = { numRuns: 1000 };

describe('numerical robustness near the edges', () => {
  it('angles within 1e−9 of 0 and of π keep the product unit and the cylinder invariant', () => {
    const nearEdge = fc.oneof(
      fc.double({ min: -1e-9, max: 1e-9, noNaN: true }),
      fc.double({ min: Math.PI - 1e-9, max: Math.PI, noNaN: true }),
      fc.double({ min: -Math.PI, max: -Math.PI + 1e-9, noNaN: true }),
    );
    fc.assert(
      fc.property(unitVec3, nearEdge, unitVec3, nearEdge, (n, phi, m, theta) => {
        const d = derive({ n, phi, m, theta });
        expect(Math.abs(norm(d.qp) - 1)).toBeLessThan(1e-14);
        expect(Math.abs(d.qpDistanceToN - d.leftCylinder.radius)).toBeLessThan(1e-14);
        expect(Math.abs(d.qpDistanceToM - d.rightCylinder.radius)).toBeLessThan(1e-14);
      }),
      RUNS,
    );
  });

  it('toAxisAngle keeps tiny angles to relative 1e−6', () => {
    fc.assert(
      fc.property(unitVec3, fc.double({ min: 1e-12, max: 1e-9, noNaN: true }), (axis, angle) => {
        const back = toAxisAngle(fromAxisAngle(axis, angle));
        expect(Math.abs(back.angle - angle) / angle).toBeLessThan(1e-6);
      }),
      RUNS,
    );
  });

  it('axes within 1e−12 of parallel give finite frames and tiny, non-negative radii', () => {
    fc.assert(
      fc.property(
        unitVec3,
        fc.double({ min: -1e-12, max: 1e-12, noNaN: true }),
        fc.boolean(),
        (n, e, flip) => {
          const s = flip ? -1 : 1;
          const m = normalizeVec3(vec3(s * n.x + e, s * n.y - e, s * n.z + e / 2));
          const d = derive({ n, phi: 0.7, m, theta: 1.1 });
          const frame = specialFrame(d.q, d.p);
          for (const c of [frame.q, frame.p, frame.rotation]) {
            for (const x of [c.w, c.x, c.y, c.z]) expect(Number.isFinite(x)).toBe(true);
          }
          expect(d.leftCylinder.radius).toBeGreaterThanOrEqual(0);
          expect(d.leftCylinder.radius).toBeLessThan(1e-11);
          expect(distanceToAxis(vectorPart(d.qp), n)).toBeLessThan(1e-11);
        },
      ),
      RUNS,
    );
  });

  it('a million chained rotations, renormalised, stay unit to 1e−12 and agree with rotating once', () => {
    const step = fromAxisAngle(vec3(1, 2, 3), 1e-3);
    let q = fromPolar(vec3(0, 0, 1), 0);
    let drift = 0;
    for (let i = 0; i < 1_000_000; i++) {
      q = mul(step, q);
      // Renormalised every 1000 products; between two, the norm must not drift by 1e−12.
      if (i % 1000 === 999) {
        drift = Math.max(drift, Math.abs(norm(q) - 1));
        q = normalize(q);
      }
    }
    expect(drift).toBeLessThan(1e-12);
    const once = fromAxisAngle(vec3(1, 2, 3), 1e-3 * 1_000_000);
    const v = vec3(0.3, -0.5, 0.8);
    const a = rotate(q, v);
    const b = rotate(once, v);
    expect(Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z)).toBeLessThan(1e-8);
  }, 60_000);
});
