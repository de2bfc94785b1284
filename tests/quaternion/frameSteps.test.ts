import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  degToRad,
  FRAME_STEP_COUNT,
  fromPolar,
  fromVector,
  IDENTITY,
  mul,
  partialFrameRotation,
  specialFormOfProduct,
  specialFrame,
  turnQuat,
  vec3,
  Z_AXIS,
  ZERO_PART,
} from '../../src/quaternion';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

describe('partialFrameRotation: the turns made so far', () => {
  it('is the identity before any turn and the whole frame after all three', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, (n, m) => {
        const frame = specialFrame(fromVector(n), fromVector(m));
        expect(partialFrameRotation(frame, 0)).toEqualQuat(IDENTITY);
        expect(partialFrameRotation(frame, FRAME_STEP_COUNT)).toEqualQuat(frame.rotation, 1e-15);
      }),
      PROPERTY_RUNS,
    );
  });

  it('adds each turn on the left, so that each step is one turn about a fixed axis', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, (n, m) => {
        const frame = specialFrame(fromVector(n), fromVector(m));
        for (let k = 1; k <= 3; k++) {
          const step = frame.steps[k - 1];
          if (!step) throw new Error('missing step');
          const expected = mul(step.rotation, partialFrameRotation(frame, k - 1));
          expect(partialFrameRotation(frame, k)).toEqualQuat(expected, 1e-15);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('zeroes q’s x after one turn, q’s y after two and p’s x after three', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, angle, angle, (n, m, phi, theta) => {
        const q = fromPolar(n, phi);
        const p = fromPolar(m, theta);
        const frame = specialFrame(fromVector(n), fromVector(m));
        const turnsMade = (k: number) => partialFrameRotation(frame, k);
        expect(Math.abs(turnQuat(turnsMade(1), q).x)).toBeLessThan(1e-12);
        const two = turnQuat(turnsMade(2), q);
        expect(Math.abs(two.x) + Math.abs(two.y)).toBeLessThan(1e-12);
        expect(Math.abs(turnQuat(turnsMade(3), p).x)).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('refuses a number of turns that a frame does not have', () => {
    const frame = specialFrame(fromVector(Z_AXIS), fromVector(vec3(1, 0, 0)));
    expect(() => partialFrameRotation(frame, 4)).toThrow(RangeError);
    expect(() => partialFrameRotation(frame, -1)).toThrow(RangeError);
    expect(() => partialFrameRotation(frame, 1.5)).toThrow(/cannot be made/);
  });
});

describe('specialFormOfProduct: (6.16)–(6.18) in the q-frame', () => {
  it('gives the product of e^{kφ} and the turned p, for any q and p', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, angle, angle, (n, m, phi, theta) => {
        const frame = specialFrame(fromVector(n), fromVector(m));
        const q = fromPolar(n, phi);
        const p = fromPolar(m, theta);
        const pInFrame = turnQuat(frame.rotation, p);
        const form = specialFormOfProduct(phi, pInFrame);
        // q in the frame is cos φ + k sin φ (6.16), and the frame keeps the product (6.15).
        expect(turnQuat(frame.rotation, q)).toEqualQuat(fromPolar(Z_AXIS, phi), 1e-12);
        expect(form.product).toEqualQuat(turnQuat(frame.rotation, mul(q, p)), 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('writes p as |p₀₃| e^{kθ₀₃} + j p₂ (6.17)', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, angle, (n, m, theta) => {
        const frame = specialFrame(fromVector(n), fromVector(m));
        const p = turnQuat(frame.rotation, fromPolar(m, theta));
        const form = specialFormOfProduct(0, p);
        if (form.theta03 === null) expect(form.p03Abs).toBeLessThan(ZERO_PART);
        else {
          expect(form.p03Abs * Math.cos(form.theta03)).toBeCloseTo(p.w, 12);
          expect(form.p03Abs * Math.sin(form.theta03)).toBeCloseTo(p.z, 12);
        }
        expect(form.p2).toBe(p.y);
        expect(form.product).toEqualQuat({ ...p, x: 0 }, 1e-15);
      }),
      PROPERTY_RUNS,
    );
  });

  it('works the numbers of a frame where q turns by 40° and p sits at 30° in (w, z)', () => {
    const p = { w: Math.cos(degToRad(30)) * 0.8, x: 0, y: 0.6, z: Math.sin(degToRad(30)) * 0.8 };
    const form = specialFormOfProduct(degToRad(40), p);
    expect(form.p03Abs).toBeCloseTo(0.8, 14);
    expect(form.theta03).toBeCloseTo(degToRad(30), 14);
    expect(form.product.w).toBeCloseTo(0.8 * Math.cos(degToRad(70)), 14);
    expect(form.product.z).toBeCloseTo(0.8 * Math.sin(degToRad(70)), 14);
    expect(form.product.x).toBeCloseTo(-0.6 * Math.sin(degToRad(40)), 14);
    expect(form.product.y).toBeCloseTo(0.6 * Math.cos(degToRad(40)), 14);
  });

  it('gives no θ₀₃ when p has no (w, z) part, or one shorter than ZERO_PART', () => {
    const form = specialFormOfProduct(1, { w: 0, x: 0, y: 1, z: 0 });
    expect(form.p03Abs).toBe(0);
    expect(form.theta03).toBeNull();
    expect(specialFormOfProduct(1, { w: ZERO_PART / 2, x: 0, y: 1, z: 0 }).theta03).toBeNull();
    expect(specialFormOfProduct(1, { w: 2 * ZERO_PART, x: 0, y: 1, z: 0 }).theta03).toBe(0);
  });
});
