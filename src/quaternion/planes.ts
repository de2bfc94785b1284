/**
 * The 2+2 split of §6 (6.7): q = (q₀ + k q₃) + (q₁ + k q₂) i = q₀₃ + q₁₂ i.
 * Each part is a "complex number" with k as its imaginary unit: q₀₃ lives in the (w, z)
 * plane and q₁₂ in the (x, y) plane.
 */
import { type Complex, complex } from './complex';
import type { Quat } from './quat';

/** The two planes of a quaternion. */
export interface TwoPlusTwo {
  /** q₀ + k q₃: re = w, im = z. */
  readonly wz: Complex;
  /** q₁ + k q₂: re = x, im = y. */
  readonly xy: Complex;
}

/**
 * Splits q into q₀₃ (the (w, z) plane) and q₁₂ (the (x, y) plane), so that q = q₀₃ + q₁₂ i.
 * In q's special frame, left multiplication by q = e^{kφ} turns both planes by +φ (6.18).
 */
export function splitTwoPlusTwo(q: Quat): TwoPlusTwo {
  return { wz: complex(q.w, q.z), xy: complex(q.x, q.y) };
}

/** Joins the two planes back: the inverse of `splitTwoPlusTwo`. */
export function joinTwoPlusTwo(parts: TwoPlusTwo): Quat {
  return { w: parts.wz.re, x: parts.xy.re, y: parts.xy.im, z: parts.wz.im };
}
