import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  absComplex,
  addComplex,
  argComplex,
  type Complex,
  complex,
  conjComplex,
  fromPolarComplex,
  mulComplex,
  negComplex,
  wrapAngle,
} from '../../src/quaternion';
import { angle, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

const anyComplex: fc.Arbitrary<Complex> = fc
  .tuple(
    fc.double({ noNaN: true, min: -10, max: 10 }),
    fc.double({ noNaN: true, min: -10, max: 10 }),
  )
  .map(([re, im]) => complex(re, im));

/** Complex numbers far enough from 0 for their argument to be well conditioned. */
const awayFromZero = anyComplex.filter((z) => absComplex(z) >= 1e-3);

function expectComplexClose(actual: Complex, expected: Complex, tolerance: number): void {
  expect(Math.abs(actual.re - expected.re)).toBeLessThanOrEqual(tolerance);
  expect(Math.abs(actual.im - expected.im)).toBeLessThanOrEqual(tolerance);
}

describe('complex numbers (§2)', () => {
  it('complex stores re and im', () => {
    expect(complex(1, -2)).toEqual({ re: 1, im: -2 });
  });

  it('i·i = −1 (2.5)', () => {
    expect(mulComplex(complex(0, 1), complex(0, 1))).toEqual({ re: -1, im: 0 });
  });

  it('(1 + 2i)(3 − i) = 5 + 5i', () => {
    expect(mulComplex(complex(1, 2), complex(3, -1))).toEqual({ re: 5, im: 5 });
  });

  it('addComplex, conjComplex and negComplex work component by component', () => {
    expect(addComplex(complex(1, 2), complex(-3, 5))).toEqual({ re: -2, im: 7 });
    expect(conjComplex(complex(1, 2))).toEqual({ re: 1, im: -2 });
    expect(negComplex(complex(1, -2))).toEqual({ re: -1, im: 2 });
  });

  it('fromPolarComplex(2, π/2) is 2i and fromPolarComplex(1, π) is −1 (2.12)', () => {
    expectComplexClose(fromPolarComplex(2, Math.PI / 2), complex(0, 2), 1e-15);
    expectComplexClose(fromPolarComplex(1, Math.PI), complex(-1, 0), 1e-15);
  });

  it('absComplex of 3 + 4i is 5 and z z̄ = |z|² (2.15)', () => {
    expect(absComplex(complex(3, 4))).toBe(5);
    expect(mulComplex(complex(3, 4), conjComplex(complex(3, 4)))).toEqual({ re: 25, im: 0 });
  });

  it('argComplex knows the axes, and is 0 for 0 by convention', () => {
    expect(argComplex(complex(2, 0))).toBe(0);
    expect(argComplex(complex(0, 2))).toBe(Math.PI / 2);
    expect(argComplex(complex(0, -2))).toBe(-Math.PI / 2);
    expect(argComplex(complex(-2, 0))).toBe(Math.PI);
    expect(argComplex(complex(0, 0))).toBe(0);
  });

  it('argComplex stays in (−π, π] on the negative real axis, even for −1 − 0i = conj(−1)', () => {
    expect(argComplex(conjComplex(complex(-1, 0)))).toBe(Math.PI);
    expect(argComplex(complex(-1, -0))).toBe(Math.PI);
  });

  it('argComplex lies in (−π, π] and undoes fromPolarComplex', () => {
    fc.assert(
      fc.property(angle, fc.double({ noNaN: true, min: 0.01, max: 10 }), (phi, r) => {
        const z = fromPolarComplex(r, phi);
        const arg = argComplex(z);
        expect(arg).toBeGreaterThan(-Math.PI);
        expect(arg).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(wrapAngle(arg - phi))).toBeLessThanOrEqual(1e-13);
        expect(Math.abs(absComplex(z) - r)).toBeLessThanOrEqual(1e-14 * r);
      }),
      PROPERTY_RUNS,
    );
  });

  it('multiplies moduli and adds arguments (2.7)', () => {
    fc.assert(
      fc.property(awayFromZero, awayFromZero, (a, b) => {
        const product = mulComplex(a, b);
        const moduli = absComplex(a) * absComplex(b);
        expect(Math.abs(absComplex(product) - moduli)).toBeLessThanOrEqual(1e-14 * moduli);
        const turn = wrapAngle(argComplex(product) - argComplex(a) - argComplex(b));
        expect(Math.abs(turn)).toBeLessThanOrEqual(1e-10);
      }),
      PROPERTY_RUNS,
    );
  });
});
