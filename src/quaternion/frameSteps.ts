/**
 * Walking to a special frame one turn at a time (§6, "Выбор специальных систем координат"),
 * and the simple form the product takes once there (6.16)–(6.18).
 */
import { complex, partAngle } from './complex';
import type { SpecialFrame } from './frames';
import { IDENTITY, mul, type Quat } from './quat';

/** How many of the three turns a partial frame can have made: 0 (none) to 3 (all). */
export const FRAME_STEP_COUNT = 3;

/**
 * The rotation after the first `made` turns of a special frame: 1, then R_y, then R_x R_y,
 * then R_z R_x R_y (= frame.rotation). Each later turn multiplies on the left, because it is
 * made about a fixed coordinate axis of the space already turned.
 * Precondition: `made` is an integer from 0 to 3; otherwise a RangeError.
 */
export function partialFrameRotation(frame: SpecialFrame, made: number): Quat {
  if (!Number.isInteger(made) || made < 0 || made > FRAME_STEP_COUNT) {
    throw new RangeError(`A special frame has turns 0 to 3; ${made} turns cannot be made.`);
  }
  let r = IDENTITY;
  for (let i = 0; i < made; i++) {
    const step = frame.steps[i];
    if (step) r = mul(step.rotation, r);
  }
  return r;
}

/** The pieces of (6.16)–(6.18) for q = e^{kφ} and p in q's special frame. */
export interface SpecialForm {
  /** |p₀₃|: the modulus of p's (w, z) part p₀ + k p₃. */
  readonly p03Abs: number;
  /** θ₀₃ = arg(p₀ + k p₃), radians in (−π, π]; null when the part counts as 0 (ZERO_PART). */
  readonly theta03: number | null;
  /** p₂: p's y-component (≥ 0 in the special frame). */
  readonly p2: number;
  /** qp by (6.18): |p₀₃| e^{k(φ+θ₀₃)} + j p₂ e^{−kφ}, written out as w + xi + yj + zk. */
  readonly product: Quat;
}

/**
 * The right-hand sides of (6.17) and (6.18): p = |p₀₃| e^{kθ₀₃} + j p₂ and
 * qp = |p₀₃| e^{k(φ+θ₀₃)} + j p₂ e^{−kφ}, where q = e^{kφ} = cos φ + k sin φ (6.16).
 * Precondition: p is in q's special frame, so p's x-component is 0 (it is ignored here);
 * then `product` equals mul(cos φ + k sin φ, p), which the tests check.
 * j p₂ e^{−kφ} = p₂ (j cos φ − i sin φ), since j k = i.
 */
export function specialFormOfProduct(phi: number, p: Quat): SpecialForm {
  const { w: p0, y: p2, z: p3 } = p;
  const p03 = complex(p0, p3);
  const p03Abs = Math.hypot(p03.re, p03.im);
  const theta03 = partAngle(p03);
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  return {
    p03Abs,
    theta03,
    p2,
    product: {
      // |p₀₃| e^{k(φ+θ₀₃)} = e^{kφ}(p₀ + k p₃): rotate (p₀, p₃) by φ.
      w: c * p0 - s * p3,
      x: -s * p2,
      y: c * p2,
      z: s * p0 + c * p3,
    },
  };
}
