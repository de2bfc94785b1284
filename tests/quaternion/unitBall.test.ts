import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  fromPolar,
  length,
  neg,
  quat,
  scale,
  toBallPoint,
  vec3,
  vectorPart,
  Z_AXIS,
} from '../../src/quaternion';
import { angle, PROPERTY_RUNS, unitQuat, unitVec3 } from '../arbitraries';

describe('toBallPoint(q): a unit quaternion seen 3+1', () => {
  it('puts vec q in the unit ball and gets q₀ back as ±√(1 − |vec q|²)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const b = toBallPoint(q);
        expect(b.radius).toBeLessThanOrEqual(1);
        expect(b.vector).toBeVec3CloseTo(vectorPart(q), 0);
        expect(b.sign * b.scalarSize).toBeCloseTo(q.w, 7);
      }),
      PROPERTY_RUNS,
    );
  });

  it('reads n = vec q / |vec q| (5.1) and φ so that q = cos φ + n sin φ (6.31)', () => {
    fc.assert(
      fc.property(unitVec3, angle, (n, phi) => {
        const q = fromPolar(n, phi);
        const b = toBallPoint(q);
        // At q = ±1 there is no axis: the test below covers that case.
        if (!b.axis) return;
        expect(fromPolar(b.axis, b.phi)).toEqualQuat(q, 1e-12);
        // (n, φ) and (−n, −φ) are the same quaternion: the axis is n when sin φ > 0, else −n.
        const along = b.axis.x * n.x + b.axis.y * n.y + b.axis.z * n.z;
        expect(along * Math.sign(Math.sin(phi))).toBeCloseTo(1, 12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('gives −q the opposite point and the opposite sign, so q and −q cover one point each', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const a = toBallPoint(q);
        const b = toBallPoint(neg(q));
        expect(b.vector).toBeVec3CloseTo(scale(a.vector, -1), 0);
        expect(b.radius).toBe(a.radius);
        if (q.w !== 0) expect(b.sign).toBe(-a.sign);
        expect(b.phi).toBeCloseTo(Math.PI - a.phi, 12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('says the axis is undefined at q = 1 and q = −1, with φ = 0 and φ = π', () => {
    const one = toBallPoint(quat(1, 0, 0, 0));
    expect(one.axis).toBeUndefined();
    expect(one.phi).toBe(0);
    expect(one.scalarSize).toBe(1);
    const minusOne = toBallPoint(quat(-1, 0, 0, 0));
    expect(minusOne.axis).toBeUndefined();
    expect(minusOne.sign).toBe(-1);
    expect(minusOne.phi).toBe(Math.PI);
    // The slider's 180° leaves sin π ≈ 1.2e−16 in vec q: still no axis.
    expect(toBallPoint(fromPolar(Z_AXIS, Math.PI)).axis).toBeUndefined();
  });

  it('puts a pure quaternion on the boundary sphere with q₀ = 0', () => {
    const b = toBallPoint(quat(0, 0.6, 0, -0.8));
    expect(b.radius).toBeCloseTo(1, 15);
    expect(b.scalarSize).toBeCloseTo(0, 7);
    expect(b.axis).toBeVec3CloseTo(vec3(0.6, 0, -0.8), 1e-15);
    expect(b.phi).toBeCloseTo(Math.PI / 2, 15);
  });

  it('keeps the square root defined when rounding makes |vec q| a little over 1', () => {
    const b = toBallPoint(quat(0, 1 + 1e-15, 0, 0));
    expect(b.radius).toBe(1);
    expect(b.scalarSize).toBe(0);
    expect(length(b.vector)).toBeGreaterThan(1);
  });
});

describe('φ ↦ φ + π', () => {
  it('turns q into −q: the same rotation, the opposite quaternion', () => {
    fc.assert(
      fc.property(unitVec3, angle, (n, phi) => {
        expect(fromPolar(n, phi + Math.PI)).toEqualQuat(neg(fromPolar(n, phi)), 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });
});
