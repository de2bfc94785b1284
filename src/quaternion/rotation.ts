/** Rotating vectors by unit quaternions, and the 3×3 matrix of the rotation. */
import type { Quat } from './quat';
import { type Vec3, vec3 } from './vec3';

/** A 3×3 matrix as three rows, so that `applyMatrix3(M, v)` = M·v. */
export type Matrix3 = readonly [
  readonly [number, number, number],
  readonly [number, number, number],
  readonly [number, number, number],
];

/**
 * vec(q v q⁻¹): v turned about vec q by 2φ, where q = cos φ + n sin φ.
 * Precondition: q is a unit quaternion (then q⁻¹ = q̄). Uses the two-cross-product form
 * v + w t + vec q × t with t = 2 vec q × v, which equals the full product and is cheaper.
 */
export function rotate(q: Quat, v: Vec3): Vec3 {
  const { w, x, y, z } = q;
  const tx = 2 * (y * v.z - z * v.y);
  const ty = 2 * (z * v.x - x * v.z);
  const tz = 2 * (x * v.y - y * v.x);
  return vec3(
    v.x + w * tx + (y * tz - z * ty),
    v.y + w * ty + (z * tx - x * tz),
    v.z + w * tz + (x * ty - y * tx),
  );
}

/**
 * The rotation matrix of the unit quaternion q: toMatrix3(q)·v = rotate(q, v).
 * Precondition: q is a unit quaternion. q and −q give the same matrix.
 */
export function toMatrix3(q: Quat): Matrix3 {
  const { w, x, y, z } = q;
  const xx = x * x;
  const yy = y * y;
  const zz = z * z;
  const xy = x * y;
  const xz = x * z;
  const yz = y * z;
  const wx = w * x;
  const wy = w * y;
  const wz = w * z;
  return [
    [1 - 2 * (yy + zz), 2 * (xy - wz), 2 * (xz + wy)],
    [2 * (xy + wz), 1 - 2 * (xx + zz), 2 * (yz - wx)],
    [2 * (xz - wy), 2 * (yz + wx), 1 - 2 * (xx + yy)],
  ];
}

/**
 * The preamble's matrix M(n, α) of the rotation by α about the unit axis n, written out
 * entry by entry as the article gives it. Precondition: n is a unit vector.
 */
export function axisAngleMatrix(n: Vec3, alpha: number): Matrix3 {
  const c = Math.cos(alpha);
  const s = Math.sin(alpha);
  const t = 1 - c;
  const { x, y, z } = n;
  return [
    [c + t * x * x, t * x * y - s * z, t * x * z + s * y],
    [t * y * x + s * z, c + t * y * y, t * y * z - s * x],
    [t * z * x - s * y, t * z * y + s * x, c + t * z * z],
  ];
}

/** M·v. */
export function applyMatrix3(m: Matrix3, v: Vec3): Vec3 {
  const [r0, r1, r2] = m;
  return vec3(
    r0[0] * v.x + r0[1] * v.y + r0[2] * v.z,
    r1[0] * v.x + r1[1] * v.y + r1[2] * v.z,
    r2[0] * v.x + r2[1] * v.y + r2[2] * v.z,
  );
}
