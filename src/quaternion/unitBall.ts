/**
 * The 3+1 view of a unit quaternion (§6, (6.1), (6.31); §8): its vector part is a point of the
 * closed unit ball, and the point fixes the scalar part up to its sign, q₀ = ±√(1 − |vec q|²).
 * Each point inside the ball carries two quaternions, q and −q, which make the same rotation.
 */
import type { Quat } from './quat';
import { type Vec3, vec3 } from './vec3';

/** Below this |vec q|, the vector part counts as zero: q = ±1 and (5.1) gives no axis. */
const NO_AXIS = 1e-9;

/** A unit quaternion as a point of the unit ball and a signed scalar beside it. */
export interface BallPoint {
  /** vec q = (q₁, q₂, q₃): the point of the ball. */
  readonly vector: Vec3;
  /** |vec q| = |sin φ|, in [0, 1]. */
  readonly radius: number;
  /** √(1 − |vec q|²) = |cos φ|: the size of q₀ that the point alone determines. */
  readonly scalarSize: number;
  /** +1 when q₀ ≥ 0, −1 when q₀ < 0: which of the two quaternions over the point q is. */
  readonly sign: 1 | -1;
  /**
   * The direction n = vec q / |vec q| of (5.1), (6.31); undefined when |vec q| < 1e−9, that is
   * at q = ±1, where every axis gives the same q.
   */
  readonly axis: Vec3 | undefined;
  /** The quaternion angle in [0, π] with q = cos φ + axis·sin φ (0 or π when axis is undefined). */
  readonly phi: number;
}

/**
 * The 3+1 view of q. Precondition: q is a unit quaternion (|q|² = 1, (6.1)); it is not
 * normalised here, and |vec q| is clamped to 1 so that the square root is always defined.
 * The axis is read as in (5.1), so for q = cos φ + n sin φ with sin φ < 0 it is −n, with the
 * angle −φ: (n, φ) and (−n, −φ) name the same quaternion.
 */
export function toBallPoint(q: Quat): BallPoint {
  const radius = Math.min(1, Math.hypot(q.x, q.y, q.z));
  // (1 − r)(1 + r) rather than 1 − r²: it keeps its digits when r is close to 1.
  const scalarSize = Math.sqrt((1 - radius) * (1 + radius));
  const hasAxis = radius >= NO_AXIS;
  return {
    vector: vec3(q.x, q.y, q.z),
    radius,
    scalarSize,
    sign: q.w < 0 ? -1 : 1,
    axis: hasAxis ? vec3(q.x / radius, q.y / radius, q.z / radius) : undefined,
    phi: Math.atan2(radius, q.w),
  };
}
