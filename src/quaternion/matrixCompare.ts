/**
 * Comparing matrices entry by entry, to show that two ways of computing one thing agree:
 * the preamble's M(n, α) against toMatrix3(q), and matrix products against quaternion products.
 */
import { type Complex, mulComplex } from './complex';
import type { ComplexMatrix2 } from './matrices';

type Entry = number | Complex;

function entryDifference(a: Entry, b: Entry): number {
  if (typeof a === 'number' && typeof b === 'number') return Math.abs(a - b);
  if (typeof a !== 'number' && typeof b !== 'number') return Math.hypot(a.re - b.re, a.im - b.im);
  throw new TypeError('Cannot compare a real entry with a complex one.');
}

/**
 * The largest |aᵢⱼ − bᵢⱼ| over all entries (for complex entries, the modulus of the
 * difference). Precondition: the matrices have the same shape; otherwise a RangeError.
 * A NaN entry gives NaN, so a broken matrix never looks like a match.
 */
export function maxEntryDifference(
  a: readonly (readonly Entry[])[],
  b: readonly (readonly Entry[])[],
): number {
  if (a.length !== b.length || a.some((row, i) => row.length !== b[i]?.length)) {
    throw new RangeError('The matrices to compare must have the same shape.');
  }
  let largest = 0;
  for (const [i, row] of a.entries()) {
    for (const [j, entry] of row.entries()) {
      const other = b[i]?.[j] ?? Number.NaN;
      const d = entryDifference(entry, other);
      if (Number.isNaN(d)) return Number.NaN;
      largest = Math.max(largest, d);
    }
  }
  return largest;
}

/** The determinant ad − bc of a 2×2 complex matrix; for toComplex2(q) it is |q|² (6.4–6.5). */
export function detComplex2(m: ComplexMatrix2): Complex {
  const ad = mulComplex(m[0][0], m[1][1]);
  const bc = mulComplex(m[0][1], m[1][0]);
  return { re: ad.re - bc.re, im: ad.im - bc.im };
}
