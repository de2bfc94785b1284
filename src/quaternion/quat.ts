/**
 * Quaternions `q = w + ix + jy + kz` as readonly records, written w-first everywhere a person
 * reads them. Hamilton's convention: ij = k, jk = i, ki = j, i² = j² = k² = −1.
 */
import { type Vec3, vec3 } from './vec3';

/** A quaternion w + ix + jy + kz. `w` is the scalar part, (x, y, z) the vector part. */
export interface Quat {
  readonly w: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** Builds a quaternion from its components, scalar part first. */
export function quat(w: number, x: number, y: number, z: number): Quat {
  return { w, x, y, z };
}

/** The identity 1. */
export const IDENTITY: Quat = Object.freeze(quat(1, 0, 0, 0));

/** The pure quaternion (0, v): a vector of 3D space seen as a quaternion. */
export function fromVector(v: Vec3): Quat {
  return quat(0, v.x, v.y, v.z);
}

/** The quaternion s + v from a scalar and a vector part (5.1). */
export function fromScalarVector(s: number, v: Vec3): Quat {
  return quat(s, v.x, v.y, v.z);
}

/** The vector part vec q = (x, y, z). */
export function vectorPart(q: Quat): Vec3 {
  return vec3(q.x, q.y, q.z);
}

/**
 * The Hamilton product ab (5.2): a₀b₀ − (a, b) + a₀b + b₀a + [a, b].
 * Applied to a vector as a b v b⁻¹ a⁻¹, so b acts first. Not commutative.
 */
export function mul(a: Quat, b: Quat): Quat {
  // Read everything into locals first, as gl-matrix does, so the order of writes cannot matter.
  const aw = a.w;
  const ax = a.x;
  const ay = a.y;
  const az = a.z;
  const bw = b.w;
  const bx = b.x;
  const by = b.y;
  const bz = b.z;
  return quat(
    aw * bw - ax * bx - ay * by - az * bz,
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
  );
}

/** The conjugate q̄ = w − ix − jy − kz (5.3). */
export function conj(q: Quat): Quat {
  return quat(q.w, -q.x, -q.y, -q.z);
}

/** −q: the same rotation as q, but a different quaternion with different products. */
export function neg(q: Quat): Quat {
  return quat(-q.w, -q.x, -q.y, -q.z);
}

/** s·q. */
export function scaleQuat(q: Quat, s: number): Quat {
  return quat(q.w * s, q.x * s, q.y * s, q.z * s);
}

/** The 4D scalar product w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂. */
export function dotQuat(a: Quat, b: Quat): number {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

/** |q|² = q q̄ (5.4). */
export function normSquared(q: Quat): number {
  return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
}

/** The norm |q| = √(q q̄) (5.4), computed without overflow. */
export function norm(q: Quat): number {
  return Math.hypot(q.w, q.x, q.y, q.z);
}

function assertInvertible(q: Quat, operation: string): number {
  const n = norm(q);
  if (!(n > 0) || !Number.isFinite(n)) {
    throw new RangeError(
      `Cannot ${operation} the quaternion ${formatQuatPlain(q)}: its norm is ${n}, and it must be a finite non-zero number.`,
    );
  }
  return n;
}

/**
 * q/|q|, the unit quaternion in the direction of q.
 * @throws RangeError for the zero quaternion (or a non-finite one).
 */
export function normalize(q: Quat): Quat {
  const n = assertInvertible(q, 'normalize');
  return quat(q.w / n, q.x / n, q.y / n, q.z / n);
}

/**
 * The inverse q⁻¹ = q̄/|q|² (5.5), for any non-zero q; for a unit q it is q̄.
 * @throws RangeError for the zero quaternion (or a non-finite one).
 */
export function inv(q: Quat): Quat {
  const n = assertInvertible(q, 'invert');
  // Divide each component by n twice: q_k/n is at most 1 in size, so this overflows or
  // underflows only when the answer does. A factor 1/n² (or 1/n/n) does so far sooner, and
  // for |q| = 1e−200 it is ∞, which turns a zero component into NaN.
  return quat(q.w / n / n, -q.x / n / n, -q.y / n / n, -q.z / n / n);
}

/** True when all four components differ by at most `tolerance` (q and −q are different). */
export function quatCloseTo(a: Quat, b: Quat, tolerance = 1e-9): boolean {
  return (
    Math.abs(a.w - b.w) <= tolerance &&
    Math.abs(a.x - b.x) <= tolerance &&
    Math.abs(a.y - b.y) <= tolerance &&
    Math.abs(a.z - b.z) <= tolerance
  );
}

/**
 * True when a and b are the same rotation: a ≈ b or a ≈ −b. Use it for rotations only;
 * as quaternions (and in products) q and −q differ.
 */
export function sameRotation(a: Quat, b: Quat, tolerance = 1e-9): boolean {
  return quatCloseTo(a, b, tolerance) || quatCloseTo(a, neg(b), tolerance);
}

function formatQuatPlain(q: Quat): string {
  return `(${q.w}, ${q.x}, ${q.y}, ${q.z})`;
}
