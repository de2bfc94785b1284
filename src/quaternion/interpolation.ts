/**
 * Three ways from one orientation to another (DESIGN.md, item 13), for the slerp chapter:
 * slerp by the short and by the long way round, the normalised component blend (nlerp), and
 * the blend of Euler angles in three.js's default order XYZ; with the angular speed of each
 * path and the numbers of slerp(q₀, q₁, t) = q₀ (q₀⁻¹ q₁)^t.
 */
import { fromEuler } from './euler';
import { fromPolar } from './polar';
import { conj, dotQuat, mul, neg, type Quat, quat } from './quat';
import { toMatrix3 } from './rotation';
import { nlerp, shortEnd, slerpArc } from './slerp';
import { type Vec3, vec3, Z_AXIS } from './vec3';

/** Below this, two unit quaternions count as one point (|q₀ − q₁| or |q₀ + q₁|). */
export const SAME_ORIENTATION = 1e-9;

/** Euler angles (radians) in the order XYZ: the rotation Rx(x) Ry(y) Rz(z), as three.js's default. */
export interface EulerXYZ {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** qx(x) qy(y) qz(z): the quaternion of three.js's Euler(x, y, z, 'XYZ') (intrinsic XYZ). */
export function fromEulerXYZ(e: EulerXYZ): Quat {
  return fromEuler({ order: 'XYZ', frame: 'intrinsic', angles: [e.x, e.y, e.z] });
}

/**
 * The Euler angles XYZ of a unit quaternion, read from its matrix exactly as three.js's
 * Euler.setFromRotationMatrix reads them, so that the chapter's Euler blend is the one a
 * three.js tween makes: y = asin m₁₃ in [−90°, 90°], x and z from atan2 in [−180°, 180°] (where
 * three.js gives −180°, so does this); at gimbal lock (|m₁₃| ≥ 0.9999999, three.js's own
 * threshold) z = 0. `toEuler(q, 'XYZ', 'intrinsic')` is the same rotation read to the last
 * digit next to the lock, with its range (−180°, 180°] and the lock flagged.
 */
export function toEulerXYZ(q: Quat): EulerXYZ {
  const m = toMatrix3(q);
  const m13 = Math.max(-1, Math.min(1, m[0][2]));
  const y = Math.asin(m13);
  if (Math.abs(m13) < 0.9999999) {
    return { x: Math.atan2(-m[1][2], m[2][2]), y, z: Math.atan2(-m[0][1], m[0][0]) };
  }
  return { x: Math.atan2(m[2][1], m[1][1]), y, z: 0 };
}

/** (1 − t) e₀ + t e₁, angle by angle, turned into a quaternion: what an Euler-angle tween does. */
export function eulerLerp(e0: EulerXYZ, e1: EulerXYZ, t: number): Quat {
  return fromEulerXYZ({
    x: (1 - t) * e0.x + t * e1.x,
    y: (1 - t) * e0.y + t * e1.y,
    z: (1 - t) * e0.z + t * e1.z,
  });
}

/**
 * q^t for a unit quaternion q = cos Ω + u sin Ω with Ω ∈ [0, π]: cos tΩ + u sin tΩ. For q = ±1
 * (no axis) it is 1 for q = 1 and, for q = −1, the turn about `fallback` (cos tπ + fallback sin tπ).
 */
export function quatPower(q: Quat, t: number, fallback: Vec3 = Z_AXIS): Quat {
  const r = Math.hypot(q.x, q.y, q.z);
  const omega = Math.atan2(r, q.w);
  if (r < SAME_ORIENTATION) {
    return q.w > 0 ? quat(1, 0, 0, 0) : fromPolar(fallback, t * Math.PI);
  }
  const s = Math.sin(t * omega) / r;
  return quat(Math.cos(t * omega), q.x * s, q.y * s, q.z * s);
}

/**
 * The great-circle arc from q₀ to q₁ (as given, no sign chosen) at t, where q₁ = −q₀ too: then
 * every great circle joins them, and the one through q₀'s own axis is taken (k for q₀ = ±1).
 */
export function greatArc(q0: Quat, q1: Quat, t: number): Quat {
  const arc = slerpArc(q0, q1, t);
  if (arc) return arc;
  const r = Math.hypot(q0.x, q0.y, q0.z);
  const axis = r < SAME_ORIENTATION ? Z_AXIS : vec3(q0.x / r, q0.y / r, q0.z / r);
  return mul(q0, fromPolar(axis, t * Math.PI));
}

/**
 * The angle of the rotation that takes the orientation a to b, in [0, π], as 4 atan2 of the
 * smaller of |a − b| and |a + b| over the larger: it keeps its digits for nearby orientations,
 * where 2 acos |a · b| loses half of them. The same for b and −b.
 */
export function turnBetween(a: Quat, b: Quat): number {
  const minus = Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
  const plus = Math.hypot(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z);
  return 4 * Math.atan2(Math.min(minus, plus), Math.max(minus, plus));
}

/** A path of orientations over t ∈ [0, 1]. */
export type OrientationPath = (t: number) => Quat;

/** The step of the central difference for an angular speed. */
const SPEED_STEP = 1e-5;

/**
 * The angular speed |ω(t)| of a path, radians per unit of t: the rotation angle between the
 * orientations at t − h and t + h over 2h (one-sided at the ends of [0, 1]).
 */
export function angularSpeed(path: OrientationPath, t: number): number {
  const a = Math.max(0, t - SPEED_STEP);
  const b = Math.min(1, t + SPEED_STEP);
  return turnBetween(path(a), path(b)) / (b - a);
}

export type InterpolationCase = 'same' | 'opposite' | 'general';

export interface InterpolationPaths {
  /** slerp towards whichever of q₁, −q₁ is nearer q₀ (three.js, gl-matrix). */
  readonly short: OrientationPath;
  /** slerp towards the other one: the long way round. */
  readonly long: OrientationPath;
  /** The normalised blend towards the short end; null where the blend passes through 0. */
  readonly nlerp: OrientationPath;
  /** The blend of the Euler angles XYZ of q₀ and q₁. */
  readonly euler: OrientationPath;
}

export interface Interpolation {
  readonly q0: Quat;
  readonly q1: Quat;
  /** q₀ · q₁, and whether q₁ is flipped for the short path (q₀ · q₁ < 0). */
  readonly dot: number;
  readonly flipped: boolean;
  /** q₀ = q₁ (nothing to interpolate), q₀ = −q₁ (one rotation, two quaternions), or neither. */
  readonly kind: InterpolationCase;
  /** The ends: ±q₁ nearer q₀ (short) and the other (long). */
  readonly shortEnd: Quat;
  readonly longEnd: Quat;
  /** The angle Ω between q₀ and the short end on S³, in [0, 90°]; the long arc is π − Ω. */
  readonly omega: number;
  /** The rotation angle from q₀ to q₁, 2Ω, and that of the long way, 2π − 2Ω. */
  readonly shortTurn: number;
  readonly longTurn: number;
  readonly euler0: EulerXYZ;
  readonly euler1: EulerXYZ;
  readonly paths: InterpolationPaths;
}

/** The three ways from q₀ to q₁. Precondition: q₀ and q₁ are unit quaternions. */
export function interpolation(q0: Quat, q1: Quat): Interpolation {
  const dot = dotQuat(q0, q1);
  const end = shortEnd(q0, q1);
  const longEnd = neg(end);
  const gap = Math.hypot(end.w - q0.w, end.x - q0.x, end.y - q0.y, end.z - q0.z);
  const kind: InterpolationCase =
    gap < SAME_ORIENTATION ? (dot > 0 ? 'same' : 'opposite') : 'general';
  const omega = Math.acos(Math.min(1, Math.abs(dot)));
  const euler0 = toEulerXYZ(q0);
  const euler1 = toEulerXYZ(q1);
  const shortPath: OrientationPath = (t) => (kind === 'general' ? greatArc(q0, end, t) : q0);
  return {
    q0,
    q1,
    dot,
    flipped: dot < 0,
    kind,
    shortEnd: end,
    longEnd,
    omega,
    shortTurn: 2 * omega,
    longTurn: 2 * Math.PI - 2 * omega,
    euler0,
    euler1,
    paths: {
      short: shortPath,
      long: (t) => greatArc(q0, longEnd, t),
      nlerp: (t) => nlerp(q0, end, t) ?? q0,
      euler: (t) => eulerLerp(euler0, euler1, t),
    },
  };
}

/** The numbers of slerp(q₀, q₁, t) = q₀ (q₀⁻¹ q₁)^t, to the end given (q₁ or −q₁). */
export interface SlerpSteps {
  /** q₀⁻¹ q₁ (q₀⁻¹ = q̄₀ for a unit q₀). */
  readonly relative: Quat;
  /** (q₀⁻¹ q₁)^t. */
  readonly power: Quat;
  /** q₀ (q₀⁻¹ q₁)^t. */
  readonly result: Quat;
}

/** slerp(q₀, q₁, t) by its product form; `fallback` is the axis of the turn when q₁ = −q₀. */
export function slerpSteps(q0: Quat, q1: Quat, t: number, fallback?: Vec3): SlerpSteps {
  const relative = mul(conj(q0), q1);
  const r = Math.hypot(q0.x, q0.y, q0.z);
  const axis = fallback ?? (r < SAME_ORIENTATION ? Z_AXIS : vec3(q0.x / r, q0.y / r, q0.z / r));
  // q₀⁻¹ (−q₀) = −1: its power turns about q₀'s axis, as greatArc does, whose turn is q₀ e^{axis tπ}.
  const power = quatPower(relative, t, axis);
  return { relative, power, result: mul(q0, power) };
}
