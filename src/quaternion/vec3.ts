/**
 * Three-component vectors as readonly records. Value semantics: nothing is changed in place.
 * A vector part of a quaternion `q = w + ix + jy + kz` is the Vec3 `(x, y, z)`.
 */

/** A vector of 3D space, or the vector part of a quaternion. */
export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** Builds a vector from its components. */
export function vec3(x: number, y: number, z: number): Vec3 {
  return { x, y, z };
}

/** The zero vector. */
export const ZERO3: Vec3 = Object.freeze(vec3(0, 0, 0));
/** The unit vectors of the axes: x (i), y (j) and z (k). */
export const X_AXIS: Vec3 = Object.freeze(vec3(1, 0, 0));
export const Y_AXIS: Vec3 = Object.freeze(vec3(0, 1, 0));
export const Z_AXIS: Vec3 = Object.freeze(vec3(0, 0, 1));

/** a + b. */
export function add(a: Vec3, b: Vec3): Vec3 {
  return vec3(a.x + b.x, a.y + b.y, a.z + b.z);
}

/** a − b. */
export function sub(a: Vec3, b: Vec3): Vec3 {
  return vec3(a.x - b.x, a.y - b.y, a.z - b.z);
}

/** s·v. */
export function scale(v: Vec3, s: number): Vec3 {
  return vec3(v.x * s, v.y * s, v.z * s);
}

/** The scalar product (a, b). */
export function dot(a: Vec3, b: Vec3): number {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

/** The vector product [a, b] = a × b, right-handed: x × y = z. */
export function cross(a: Vec3, b: Vec3): Vec3 {
  return vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/** |v|, computed without overflow for large components. */
export function length(v: Vec3): number {
  return Math.hypot(v.x, v.y, v.z);
}

/**
 * v/|v|.
 * @throws RangeError when v is zero or not finite: such a vector has no direction.
 */
export function normalizeVec3(v: Vec3, what = 'vector'): Vec3 {
  const len = length(v);
  if (!(len > 0) || !Number.isFinite(len)) {
    throw new RangeError(
      `The ${what} has no direction: its length is ${len}, and it must be a finite non-zero number.`,
    );
  }
  return vec3(v.x / len, v.y / len, v.z / len);
}

/**
 * The part of v perpendicular to the direction `axis` (written v⊥n in DESIGN.md).
 * Precondition: `axis` is a unit vector.
 */
export function perpendicularPart(v: Vec3, axis: Vec3): Vec3 {
  const along = dot(v, axis);
  return vec3(v.x - along * axis.x, v.y - along * axis.y, v.z - along * axis.z);
}

/**
 * The distance from the point v to the line through the origin along `axis`: |v⊥n|.
 * It is the radius of the cylinder about that axis on which v lies.
 * Precondition: `axis` is a unit vector.
 */
export function distanceToAxis(v: Vec3, axis: Vec3): number {
  // |v × n| is better conditioned than |v − (v·n)n| when v is nearly along n.
  return length(cross(v, axis));
}

/** The angle between two non-zero vectors, in [0, π]; atan2 keeps it accurate near 0 and π. */
export function angleBetween(a: Vec3, b: Vec3): number {
  return Math.atan2(length(cross(a, b)), dot(a, b));
}

/**
 * A unit vector perpendicular to the unit vector `n`, chosen stably: it is the normalised
 * cross product of n with the coordinate axis least aligned with n.
 */
export function anyPerpendicular(n: Vec3): Vec3 {
  const ax = Math.abs(n.x);
  const ay = Math.abs(n.y);
  const az = Math.abs(n.z);
  const helper = ax <= ay && ax <= az ? X_AXIS : ay <= az ? Y_AXIS : Z_AXIS;
  return normalizeVec3(cross(n, helper));
}

/** True when every component differs by at most `tolerance`. */
export function vec3CloseTo(a: Vec3, b: Vec3, tolerance = 1e-9): boolean {
  return (
    Math.abs(a.x - b.x) <= tolerance &&
    Math.abs(a.y - b.y) <= tolerance &&
    Math.abs(a.z - b.z) <= tolerance
  );
}
