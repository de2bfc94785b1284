/**
 * The complex-numbers chapter's numbers, from the core. Its choices (the factors, the zoom,
 * the helpers drawn) live in the main store so that the link carries them.
 */
import {
  absComplex,
  argComplex,
  type Complex,
  conjComplex,
  fromPolarComplex,
  mulComplex,
} from '../../quaternion';

import { MAX_MODULUS } from './state';

export { COMPLEX_EXTENTS as EXTENTS } from './state';

/** z with its modulus clamped into [0, MAX_MODULUS], direction kept. */
export function clampModulus(z: Complex): Complex {
  const r = absComplex(z);
  if (r <= MAX_MODULUS) return z;
  return fromPolarComplex(MAX_MODULUS, argComplex(z));
}

/** The numbers the chapter shows, all from the core: moduli, angles, product, conjugates. */
export interface ComplexPicture {
  readonly z1: Complex;
  readonly z2: Complex;
  readonly r1: number;
  readonly r2: number;
  /** Principal angles in (−π, π]. */
  readonly phi1: number;
  readonly phi2: number;
  readonly product: Complex;
  readonly rProduct: number;
  /** r₁r₂, by the rule (2.7): equal to rProduct to rounding. */
  readonly r1r2: number;
  /** φ₁ + φ₂ as added, in (−2π, 2π]: the product's angle before wrapping. */
  readonly phiSum: number;
  /** The product's principal angle. */
  readonly phiProduct: number;
  readonly conj1: Complex;
  readonly conj2: Complex;
  /** z₁ z̄₁ and z₂ z̄₂: real, |z|². */
  readonly norm1: Complex;
  readonly norm2: Complex;
  /** e^{iφ₁} = cos φ₁ + i sin φ₁ (2.13). */
  readonly euler1: Complex;
}

let last: { z1: Complex; z2: Complex; picture: ComplexPicture } | undefined;

/** The picture of z₁ and z₂; the same object while they are unchanged. */
export function complexPicture(z1: Complex, z2: Complex): ComplexPicture {
  if (last && last.z1 === z1 && last.z2 === z2) return last.picture;
  const product = mulComplex(z1, z2);
  const phi1 = argComplex(z1);
  const phi2 = argComplex(z2);
  const conj1 = conjComplex(z1);
  const conj2 = conjComplex(z2);
  const picture: ComplexPicture = {
    z1,
    z2,
    r1: absComplex(z1),
    r2: absComplex(z2),
    phi1,
    phi2,
    product,
    rProduct: absComplex(product),
    r1r2: absComplex(z1) * absComplex(z2),
    phiSum: phi1 + phi2,
    phiProduct: argComplex(product),
    conj1,
    conj2,
    norm1: mulComplex(z1, conj1),
    norm2: mulComplex(z2, conj2),
    euler1: fromPolarComplex(1, phi1),
  };
  last = { z1, z2, picture };
  return picture;
}
