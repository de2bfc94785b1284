/**
 * Interpolating orientations (DESIGN.md, item 13): slerp(q₀, q₁, t) = q₀ (q₀⁻¹ q₁)^t runs along
 * the great circle of S³ from q₀ to q₁ at constant speed. q₁ and −q₁ are one rotation but two
 * paths: the short one, where dot(q₀, q₁) ≥ 0 (what three.js and gl-matrix take), and the long
 * way round. The naive alternatives, for comparison: the normalised component-wise blend.
 */
import { dotQuat, neg, normalize, type Quat, quat } from './quat';

/** Below this sin Ω, q₀ and q₁ count as one point (or opposite points) of S³. */
const SAME_POINT = 1e-9;

/**
 * The point at t ∈ [0, 1] of the great-circle arc from q₀ to q₁ as given, without choosing a
 * sign: sin((1 − t)Ω)/sin Ω · q₀ + sin(tΩ)/sin Ω · q₁, cos Ω = q₀ · q₁. For q₁ = q₀ it is q₀;
 * for q₁ = −q₀ every great circle joins them and null is returned.
 * Precondition: q₀ and q₁ are unit quaternions.
 */
export function slerpArc(q0: Quat, q1: Quat, t: number): Quat | null {
  const cos = Math.max(-1, Math.min(1, dotQuat(q0, q1)));
  const omega = Math.acos(cos);
  const sin = Math.sin(omega);
  if (sin < SAME_POINT) {
    if (cos > 0) return q0;
    return null;
  }
  const a = Math.sin((1 - t) * omega) / sin;
  const b = Math.sin(t * omega) / sin;
  return quat(a * q0.w + b * q1.w, a * q0.x + b * q1.x, a * q0.y + b * q1.y, a * q0.z + b * q1.z);
}

/** Which of q₁ and −q₁ the short path ends at: the one with dot(q₀, ·) ≥ 0. */
export function shortEnd(q0: Quat, q1: Quat): Quat {
  return dotQuat(q0, q1) < 0 ? neg(q1) : q1;
}

/**
 * slerp by the shorter way, as three.js's `slerpQuaternions` and gl-matrix's `quat.slerp` do:
 * towards whichever of q₁ and −q₁ is nearer q₀. Never null: q₁ = −q₀ is the same point then.
 */
export function slerpShort(q0: Quat, q1: Quat, t: number): Quat {
  return slerpArc(q0, shortEnd(q0, q1), t) ?? q0;
}

/** The normalised component-wise blend (1 − t) q₀ + t q₁ ("nlerp"); null where it is 0. */
export function nlerp(q0: Quat, q1: Quat, t: number): Quat | null {
  const blend = quat(
    (1 - t) * q0.w + t * q1.w,
    (1 - t) * q0.x + t * q1.x,
    (1 - t) * q0.y + t * q1.y,
    (1 - t) * q0.z + t * q1.z,
  );
  if (Math.hypot(blend.w, blend.x, blend.y, blend.z) < SAME_POINT) return null;
  return normalize(blend);
}

/**
 * The angle of the rotation that takes the orientation a to b, in [0, π]: 2 acos |a · b|. It is
 * the same for b and −b, since they are one rotation.
 */
export function rotationDistance(a: Quat, b: Quat): number {
  return 2 * Math.acos(Math.min(1, Math.abs(dotQuat(a, b))));
}
