/**
 * The double cover (DESIGN.md, item 12): R(q) = R(−q), so the quaternion goes once round a great
 * circle of S³ (1 → −1 → 1) while the rotation it makes turns 720°. The ball of rotations, and
 * one explicit homotopy for the belt (Dirac) trick.
 */
import { type Quat, quat } from './quat';
import { type Vec3, vec3 } from './vec3';

/**
 * The rotation of the unit quaternion q as a point of the ball of rotations: the rotation by
 * α ∈ [0, π] about the unit axis n is the point (α/π) n. q and −q give the same point; at
 * α = π, the two opposite points of the surface are the same rotation and the one with q's own
 * sign of axis is returned.
 */
export function rotationBallPoint(q: Quat): Vec3 {
  // The sign with w ≥ 0 gives α = 2 acos w in [0, π].
  const s = q.w < 0 ? -1 : 1;
  const [w, x, y, z] = [s * q.w, s * q.x, s * q.y, s * q.z];
  const r = Math.hypot(x, y, z);
  if (r < 1e-12) return vec3(0, 0, 0);
  const alpha = 2 * Math.atan2(r, w);
  const k = alpha / Math.PI / r;
  return vec3(x * k, y * k, z * k);
}

/**
 * The belt trick's homotopy: with a = (1 − s) π/2,
 * H(s, t) = (sin²a + cos²a cos t) + i sin a cos a (1 − cos t) + k cos a sin t.
 * A unit quaternion for every s ∈ [0, 1], t ∈ [0, 2π]; H(0, t) = 1 (the wall), H(1, t) =
 * cos t + k sin t (the object, turning 720° about z as t runs to 2π), H(s, 0) = H(s, 2π) = 1 (the
 * belt flat at the start and at the end). The belt's cross-section at s is turned by R(H(s, t)).
 */
export function beltHomotopy(s: number, t: number): Quat {
  const a = ((1 - s) * Math.PI) / 2;
  const [sa, ca] = [Math.sin(a), Math.cos(a)];
  const ct = Math.cos(t);
  return quat(sa * sa + ca * ca * ct, sa * ca * (1 - ct), 0, ca * Math.sin(t));
}
