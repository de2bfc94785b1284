import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { easeTurn } from '../../src/scene/FrameGroup';

describe('the turn into a new frame (easeTurn)', () => {
  it('starts and ends at rest, and is half-way at half time', () => {
    expect(easeTurn(0)).toBe(0);
    expect(easeTurn(1)).toBe(1);
    expect(easeTurn(0.5)).toBeCloseTo(0.5, 12);
    const h = 1e-4;
    expect(easeTurn(h) / h).toBeLessThan(1e-3);
    expect((1 - easeTurn(1 - h)) / h).toBeLessThan(1e-3);
  });

  it('only goes forward, and never past the new frame', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b) => {
          const [s, t] = a <= b ? [a, b] : [b, a];
          expect(easeTurn(s)).toBeLessThanOrEqual(easeTurn(t));
          expect(easeTurn(t)).toBeGreaterThanOrEqual(0);
          expect(easeTurn(t)).toBeLessThanOrEqual(1);
        },
      ),
    );
  });
});
