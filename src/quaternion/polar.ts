/**
 * The polar form of a unit quaternion, q = cos φ + n sin φ (6.31), and its rotation.
 * φ is the quaternion's own angle; the rotation v ↦ q v q⁻¹ turns by 2φ.
 */
import { wrapAngle } from './angles';
import { type Quat, quat, vectorPart } from './quat';
import { length, normalizeVec3, type Vec3, vec3, Z_AXIS } from './vec3';

/**
 * cos φ + n sin φ (6.31), where n = axis/|axis|.
 * @param axis any non-zero vector; only its direction is used.
 * @param phi the quaternion angle φ in radians (the rotation it makes is 2φ).
 * @throws RangeError when the axis is zero.
 */
export function fromPolar(axis: Vec3, phi: number): Quat {
  const n = normalizeVec3(axis, 'axis');
  const s = Math.sin(phi);
  return quat(Math.cos(phi), n.x * s, n.y * s, n.z * s);
}

/**
 * The unit quaternion of the rotation by `angle` about `axis` (right-hand rule), that is
 * fromPolar(axis, angle / 2).
 * @throws RangeError when the axis is zero.
 */
export function fromAxisAngle(axis: Vec3, angle: number): Quat {
  return fromPolar(axis, angle / 2);
}

/** The polar form of a unit quaternion: q = cos phi + axis sin phi. */
export interface Polar {
  /** A unit vector. For q = ±1 the axis is undefined and +z is returned, by convention. */
  readonly axis: Vec3;
  /** The quaternion angle φ in [0, π]. */
  readonly phi: number;
}

/**
 * The polar form (6.31) of q, with φ in [0, π] and a unit axis.
 * Precondition: q is a unit quaternion (it is not normalised here).
 * When vec q = 0 (q = ±1) any axis will do; +z is returned so that the answer is defined.
 * Uses atan2(|vec q|, w), which stays accurate near φ = 0 and φ = π, where acos(w) loses
 * half its digits.
 */
export function toPolar(q: Quat): Polar {
  const v = vectorPart(q);
  const s = length(v);
  const phi = Math.atan2(s, q.w);
  // Divide rather than multiply by 1/s: for a subnormal s, 1/s is ∞ and the axis would be NaN.
  const axis = s > 0 ? vec3(v.x / s, v.y / s, v.z / s) : Z_AXIS;
  return { axis, phi };
}

/** A rotation as an axis and an angle. */
export interface AxisAngle {
  /** A unit vector; +z when the rotation is the identity (any axis will do there). */
  readonly axis: Vec3;
  /** The rotation angle 2φ in [0, 2π]. */
  readonly angle: number;
}

/**
 * The rotation made by the unit quaternion q, as an axis and an angle in [0, 2π], so that
 * fromAxisAngle(axis, angle) gives back q itself (not −q).
 * Precondition: q is a unit quaternion. Accurate near the identity (no acos).
 */
export function toAxisAngle(q: Quat): AxisAngle {
  const { axis, phi } = toPolar(q);
  return { axis, angle: 2 * phi };
}

/**
 * The direction of an axis given by azimuth (from +x towards +y, about z) and elevation
 * (from the xy-plane towards +z), in radians.
 */
export function axisFromSpherical(azimuth: number, elevation: number): Vec3 {
  const c = Math.cos(elevation);
  return vec3(c * Math.cos(azimuth), c * Math.sin(azimuth), Math.sin(elevation));
}

/** Azimuth in (−π, π] and elevation in [−π/2, π/2] of a non-zero vector. */
export function sphericalFromAxis(axis: Vec3): { azimuth: number; elevation: number } {
  const n = normalizeVec3(axis, 'axis');
  // atan2 returns −π for y = −0 or a tiny negative y (with x < 0); wrapAngle maps it to π.
  const azimuth = n.x === 0 && n.y === 0 ? 0 : wrapAngle(Math.atan2(n.y, n.x));
  const elevation = Math.atan2(n.z, Math.hypot(n.x, n.y));
  return { azimuth, elevation };
}
