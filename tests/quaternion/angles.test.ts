import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import { degToRad, radToDeg, wrapAngle } from '../../src/quaternion';
import { PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

describe('degToRad and radToDeg', () => {
  it('180° is π and π/2 is 90°', () => {
    expect(degToRad(180)).toBe(Math.PI);
    expect(degToRad(-90)).toBe(-Math.PI / 2);
    expect(radToDeg(Math.PI / 2)).toBe(90);
    expect(radToDeg(0)).toBe(0);
  });

  it('are inverse to each other', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, min: -1e6, max: 1e6 }), (deg) => {
        expect(Math.abs(radToDeg(degToRad(deg)) - deg)).toBeLessThanOrEqual(
          1e-15 * Math.max(1, Math.abs(deg)),
        );
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('wrapAngle', () => {
  it('keeps angles already in (−π, π] and maps −π to π', () => {
    expect(wrapAngle(0)).toBe(0);
    expect(wrapAngle(1)).toBe(1);
    expect(wrapAngle(-3)).toBe(-3);
    expect(wrapAngle(Math.PI)).toBe(Math.PI);
    expect(wrapAngle(-Math.PI)).toBe(Math.PI);
  });

  it('wraps whole turns away', () => {
    expect(wrapAngle((3 * Math.PI) / 2)).toBeCloseTo(-Math.PI / 2, 14);
    expect(wrapAngle((-3 * Math.PI) / 2)).toBeCloseTo(Math.PI / 2, 14);
    expect(wrapAngle(2 * Math.PI)).toBe(0);
    expect(wrapAngle(7 * Math.PI + 0.5)).toBeCloseTo(-Math.PI + 0.5, 12);
  });

  it('lands in (−π, π] and differs from its input by whole turns', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, min: -1e4, max: 1e4 }), (rad) => {
        const wrapped = wrapAngle(rad);
        expect(wrapped).toBeGreaterThan(-Math.PI);
        expect(wrapped).toBeLessThanOrEqual(Math.PI);
        const turns = (rad - wrapped) / (2 * Math.PI);
        expect(Math.abs(turns - Math.round(turns))).toBeLessThanOrEqual(1e-9);
      }),
      PROPERTY_RUNS,
    );
  });

  it.each([Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY])(
    'throws a RangeError for %s',
    (rad) => {
      expect(() => wrapAngle(rad)).toThrow(RangeError);
      expect(() => wrapAngle(rad)).toThrow(`The angle ${rad} is not a finite number.`);
    },
  );
});
