import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  type Complex,
  complex,
  fromPolar,
  fromPolarComplex,
  joinTwoPlusTwo,
  mul,
  mulComplex,
  norm,
  quat,
  splitTwoPlusTwo,
  Z_AXIS,
} from '../../src/quaternion';
import { angle, anyQuat, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

const I = quat(0, 1, 0, 0);

function expectComplexClose(actual: Complex, expected: Complex, tolerance: number): void {
  expect(Math.abs(actual.re - expected.re)).toBeLessThanOrEqual(tolerance);
  expect(Math.abs(actual.im - expected.im)).toBeLessThanOrEqual(tolerance);
}

describe('splitTwoPlusTwo and joinTwoPlusTwo (6.7)', () => {
  it('split 1 + 2i + 3j + 4k into q₀₃ = 1 + 4k and q₁₂ = 2 + 3k', () => {
    expect(splitTwoPlusTwo(quat(1, 2, 3, 4))).toEqual({ wz: complex(1, 4), xy: complex(2, 3) });
    expect(joinTwoPlusTwo({ wz: complex(1, 4), xy: complex(2, 3) })).toEqual(quat(1, 2, 3, 4));
  });

  it('undo each other, both ways round', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (q, other) => {
        expect(joinTwoPlusTwo(splitTwoPlusTwo(q))).toEqualQuat(q, 0);
        const parts = splitTwoPlusTwo(other);
        expect(splitTwoPlusTwo(joinTwoPlusTwo(parts))).toEqual(parts);
      }),
      PROPERTY_RUNS,
    );
  });

  it('satisfy q = q₀₃ + q₁₂·i as quaternions: q₀ + k q₃ + (q₁ + k q₂) i', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const { wz, xy } = splitTwoPlusTwo(q);
        const q03 = quat(wz.re, 0, 0, wz.im);
        const q12TimesI = mul(quat(xy.re, 0, 0, xy.im), I);
        const sum = quat(
          q03.w + q12TimesI.w,
          q03.x + q12TimesI.x,
          q03.y + q12TimesI.y,
          q03.z + q12TimesI.z,
        );
        expect(sum).toEqualQuat(q, 0);
      }),
      PROPERTY_RUNS,
    );
  });

  it('left multiplication by e^{kφ} turns both planes by +φ', () => {
    fc.assert(
      fc.property(angle, anyQuat, (phi, p) => {
        const turn = fromPolarComplex(1, phi);
        const before = splitTwoPlusTwo(p);
        const after = splitTwoPlusTwo(mul(fromPolar(Z_AXIS, phi), p));
        const tolerance = 1e-14 * norm(p);
        expectComplexClose(after.wz, mulComplex(turn, before.wz), tolerance);
        expectComplexClose(after.xy, mulComplex(turn, before.xy), tolerance);
      }),
      PROPERTY_RUNS,
    );
  });

  it('right multiplication by e^{kθ} turns the (w, z) plane by +θ and the (x, y) plane by −θ', () => {
    fc.assert(
      fc.property(anyQuat, angle, (q, theta) => {
        const before = splitTwoPlusTwo(q);
        const after = splitTwoPlusTwo(mul(q, fromPolar(Z_AXIS, theta)));
        const tolerance = 1e-14 * norm(q);
        expectComplexClose(after.wz, mulComplex(fromPolarComplex(1, theta), before.wz), tolerance);
        expectComplexClose(after.xy, mulComplex(fromPolarComplex(1, -theta), before.xy), tolerance);
      }),
      PROPERTY_RUNS,
    );
  });
});
