/**
 * Conjugation q p q⁻¹ (§6, (6.24)–(6.29)): the scalar part of p is kept and vec p turns by 2φ
 * about n, where q = cos φ + n sin φ (DESIGN.md geometry 4). Here are the pieces the rotation
 * chapter shows as numbers: the product itself, the turn it makes, and the article's
 * computation in q's special frame, step by step.
 */

import { complex, partAngle } from './complex';
import { turnQuat } from './frames';
import { inv, mul, type Quat } from './quat';
import { cross, dot, length, perpendicularPart, type Vec3 } from './vec3';

/** Shorter perpendicular parts than this have no direction to measure a turn from. */
const NO_DIRECTION = 1e-9;

/**
 * q p q⁻¹ (6.24), computed as two Hamilton products q (p q⁻¹), for any non-zero q.
 * Unlike `rotate`, which is quadratic in q by construction, every factor here carries q's
 * sign, so finding the same answer for q and −q is a check and not a tautology.
 * @throws RangeError for the zero quaternion q.
 */
export function sandwichProduct(q: Quat, p: Quat): Quat {
  return mul(q, mul(p, inv(q)));
}

/**
 * The signed angle in (−π, π] by which the part of `from` perpendicular to `axis` must turn
 * about `axis` (right-hand rule: counter-clockwise seen from the tip of the axis) to point
 * along the part of `to` perpendicular to `axis`. Lengths do not matter, only directions.
 * Precondition: `axis` is a unit vector.
 * Returns undefined when either perpendicular part is shorter than 1e−9: a vector on the
 * axis (or the zero vector) has no direction about it, so there is no turn to measure.
 */
export function perpendicularTurn(from: Vec3, to: Vec3, axis: Vec3): number | undefined {
  const a = perpendicularPart(from, axis);
  const b = perpendicularPart(to, axis);
  if (!(length(a) > NO_DIRECTION) || !(length(b) > NO_DIRECTION)) return undefined;
  const angle = Math.atan2(dot(cross(a, b), axis), dot(a, b));
  // atan2 gives −π for a half turn with a tiny negative sine; (−π, π] reports it as +π.
  return angle <= -Math.PI ? Math.PI : angle;
}

/**
 * The article's computation of q p q⁻¹ in q's special frame, where q = e^{kφ} and
 * p = |p₀₃| e^{kθ₀₃} + j p₂ (6.17), (6.29). All quaternions here are frame components.
 */
export interface FrameConjugation {
  /** p in the frame (6.29); its i-component is 0 in the special frame (to rounding). */
  readonly p: Quat;
  /** |p₀₃| = |p₀ + k p₃|, the size of p's (w, z) part. */
  readonly p03: number;
  /** θ₀₃ = arg(p₀ + k p₃), radians in (−π, π]; null when the part counts as 0 (ZERO_PART). */
  readonly theta03: number | null;
  /** p₂, the j-component of p in the frame. */
  readonly p2: number;
  /**
   * (6.25) p q⁻¹ = |p₀₃| e^{k(θ₀₃−φ)} + j p₂ e^{−kφ}: the (w, z) part turned by −φ, the (x, y)
   * part by +φ.
   */
  readonly pqInv: Quat;
  /** (6.26), (6.28) q (p q⁻¹) = |p₀₃| e^{kθ₀₃} + j p₂ e^{−k 2φ}: (w, z) back, (x, y) by 2φ. */
  readonly qpqInv: Quat;
}

/**
 * Evaluates (6.25)–(6.29) in the frame turned by `rotation`.
 * Preconditions: `rotation` is a unit quaternion that turns q's axis n onto +z, so that q is
 * e^{kφ} in the frame (derive's qFrame.rotation does, for every φ, also at q = ±1). Then the
 * results are the frame components of p q⁻¹ and q p q⁻¹ exactly. If p also has no i-part
 * in the frame (the special frame), they are the article's formulas term for term; an i-part,
 * if any, is turned with the j-part.
 */
export function conjugationInFrame(rotation: Quat, phi: number, p: Quat): FrameConjugation {
  const pF = turnQuat(rotation, p);
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  const c2 = Math.cos(2 * phi);
  const s2 = Math.sin(2 * phi);
  return {
    p: pF,
    p03: Math.hypot(pF.w, pF.z),
    theta03: partAngle(complex(pF.w, pF.z)),
    p2: pF.y,
    // (p₀ + k p₃) e^{−kφ}, and (i x + j y) e^{−kφ} = the (x, y) part turned by +φ.
    pqInv: {
      w: pF.w * c + pF.z * s,
      x: pF.x * c - pF.y * s,
      y: pF.x * s + pF.y * c,
      z: pF.z * c - pF.w * s,
    },
    qpqInv: {
      w: pF.w,
      x: pF.x * c2 - pF.y * s2,
      y: pF.x * s2 + pF.y * c2,
      z: pF.z,
    },
  };
}
