/** Complex numbers as readonly records, for §2 and for the 2+2 planes of §6. */
import { wrapAngle } from './angles';
import { ZERO_PART } from './tolerances';

/** re + i·im. */
export interface Complex {
  readonly re: number;
  readonly im: number;
}

/** Builds a complex number. */
export function complex(re: number, im: number): Complex {
  return { re, im };
}

/** r e^{iφ} = r cos φ + i r sin φ (2.14). */
export function fromPolarComplex(r: number, phi: number): Complex {
  return complex(r * Math.cos(phi), r * Math.sin(phi));
}

/** The product: moduli multiply, arguments add. */
export function mulComplex(a: Complex, b: Complex): Complex {
  return complex(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re);
}

/** a + b. */
export function addComplex(a: Complex, b: Complex): Complex {
  return complex(a.re + b.re, a.im + b.im);
}

/** The conjugate z̄ = re − i·im. */
export function conjComplex(z: Complex): Complex {
  return complex(z.re, -z.im);
}

/** −z. */
export function negComplex(z: Complex): Complex {
  return complex(-z.re, -z.im);
}

/** |z|. */
export function absComplex(z: Complex): number {
  return Math.hypot(z.re, z.im);
}

/** arg z in (−π, π]; 0 for z = 0, by convention. */
export function argComplex(z: Complex): number {
  // atan2 returns −π for im = −0 (as in conj(−1)) or a tiny negative im; wrapAngle maps it to π.
  return z.re === 0 && z.im === 0 ? 0 : wrapAngle(Math.atan2(z.im, z.re));
}

/**
 * The angle of a part of the 2+2 split (6.7), in (−π, π], or null when the part counts as 0
 * (shorter than ZERO_PART): then its polar form is 0 and it has no angle.
 */
export function partAngle(z: Complex): number | null {
  return absComplex(z) < ZERO_PART ? null : argComplex(z);
}
