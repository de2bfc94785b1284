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

/**
 * The unit quaternion of the shortest turn that takes the direction of a to that of b:
 * rotate(q, â) = b̂, about â × b̂ by the angle α = atan2(|â × b̂|, â·b̂) between them (w ≥ 0).
 * The angle is read from both the sine and the cosine, so it stays accurate near 0 and near
 * 180°. When b̂ = −â to within 1e−12, every axis ⊥ â gives a half turn; the one ⊥ â in the plane
 * of â and the coordinate axis least along â is chosen. Precondition: a and b are non-zero.
 */
export function rotationBetween(a: Vec3, b: Vec3): Quat {
  const la = Math.hypot(a.x, a.y, a.z);
  const lb = Math.hypot(b.x, b.y, b.z);
  const u = vec3(a.x / la, a.y / la, a.z / la);
  const v = vec3(b.x / lb, b.y / lb, b.z / lb);
  const c = vec3(u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x);
  const sine = Math.hypot(c.x, c.y, c.z);
  const cosine = u.x * v.x + u.y * v.y + u.z * v.z;
  if (cosine < 0 && sine < 1e-12) {
    // Opposite directions: a half turn about an axis ⊥ u.
    const ax = Math.abs(u.x);
    const ay = Math.abs(u.y);
    const az = Math.abs(u.z);
    const e = ax <= ay && ax <= az ? vec3(1, 0, 0) : ay <= az ? vec3(0, 1, 0) : vec3(0, 0, 1);
    const p = vec3(u.y * e.z - u.z * e.y, u.z * e.x - u.x * e.z, u.x * e.y - u.y * e.x);
    const r = Math.hypot(p.x, p.y, p.z);
    return { w: 0, x: p.x / r, y: p.y / r, z: p.z / r };
  }
  if (sine === 0) return { w: 1, x: 0, y: 0, z: 0 };
  const half = Math.atan2(sine, cosine) / 2;
  const k = Math.sin(half) / sine;
  return { w: Math.cos(half), x: c.x * k, y: c.y * k, z: c.z * k };
}
