/**
 * The units 1, i, j, k and their multiplication table (4.1), and the article's rotated basis
 * i′, j′, k′ (4.1.7–4.1.10), which multiplies by the same table because it is a turned copy
 * of i, j, k (DESIGN.md geometry 9).
 */
import { fromAxisAngle } from './polar';
import { mul, type Quat, quat } from './quat';
import type { Matrix3 } from './rotation';
import { length, type Vec3, vec3, Z_AXIS } from './vec3';

/** A basis unit of the quaternions. */
export type BasisUnit = '1' | 'i' | 'j' | 'k';

/** The units in the order of the components, w-first. */
export const BASIS_UNITS: readonly BasisUnit[] = Object.freeze(['1', 'i', 'j', 'k'] as const);

/** A basis unit with a sign, such as −k. */
export interface SignedUnit {
  readonly sign: 1 | -1;
  readonly unit: BasisUnit;
}

/** The unit as a quaternion: 1, i, j or k. */
export function basisQuat(unit: BasisUnit): Quat {
  return quat(
    unit === '1' ? 1 : 0,
    unit === 'i' ? 1 : 0,
    unit === 'j' ? 1 : 0,
    unit === 'k' ? 1 : 0,
  );
}

/**
 * The product ab of two units, read back from the core's Hamilton product `mul` (not from a
 * stored table), so the table on screen is the one every other number obeys: ij = k, ji = −k,
 * i² = −1 (4.1, 4.1.1).
 */
export function unitProduct(a: BasisUnit, b: BasisUnit): SignedUnit {
  const product = mul(basisQuat(a), basisQuat(b));
  const components = [product.w, product.x, product.y, product.z];
  const index = components.findIndex((c) => c !== 0);
  const unit = BASIS_UNITS[index] ?? '1';
  return { sign: (components[index] ?? 1) < 0 ? -1 : 1, unit };
}

/** The article's i′, j′ and k′ (4.1.7–4.1.9), as printed. */
export const ROTATED_BASIS = Object.freeze({
  i: Object.freeze(vec3(0.549697, -0.0336984, 0.834673)),
  j: Object.freeze(vec3(0.593344, 0.719079, -0.361731)),
  k: Object.freeze(vec3(-0.588012, 0.694097, 0.415274)),
});

/** A rotation as an axis, an angle and its unit quaternion. */
export interface BasisRotation {
  /** Unit axis; +z for the identity, where any axis will do. */
  readonly axis: Vec3;
  /** Rotation angle in [0, π]. */
  readonly angle: number;
  /** fromAxisAngle(axis, angle). */
  readonly rotation: Quat;
}

/**
 * The rotation that takes i, j, k to the columns a, b, c: the unit quaternion nearest to the
 * matrix [a b c], by Shepperd's method (stable for every angle, including near 180°).
 * Preconditions: a, b, c are close to orthonormal and right-handed; a printed basis such as
 * the article's is off by about 1e−6, and the answer is the rotation closest to it.
 */
export function rotationFromBasis(a: Vec3, b: Vec3, c: Vec3): BasisRotation {
  const m: Matrix3 = [
    [a.x, b.x, c.x],
    [a.y, b.y, c.y],
    [a.z, b.z, c.z],
  ];
  const [r0, r1, r2] = m;
  const trace = r0[0] + r1[1] + r2[2];
  // Pick the largest of 4w², 4x², 4y², 4z² to divide by, so no division is by a small number.
  let q: Quat;
  if (trace >= r0[0] && trace >= r1[1] && trace >= r2[2]) {
    const s = 2 * Math.sqrt(Math.max(1 + trace, 0));
    q = quat(s / 4, (r2[1] - r1[2]) / s, (r0[2] - r2[0]) / s, (r1[0] - r0[1]) / s);
  } else if (r0[0] >= r1[1] && r0[0] >= r2[2]) {
    const s = 2 * Math.sqrt(Math.max(1 + r0[0] - r1[1] - r2[2], 0));
    q = quat((r2[1] - r1[2]) / s, s / 4, (r0[1] + r1[0]) / s, (r0[2] + r2[0]) / s);
  } else if (r1[1] >= r2[2]) {
    const s = 2 * Math.sqrt(Math.max(1 + r1[1] - r0[0] - r2[2], 0));
    q = quat((r0[2] - r2[0]) / s, (r0[1] + r1[0]) / s, s / 4, (r1[2] + r2[1]) / s);
  } else {
    const s = 2 * Math.sqrt(Math.max(1 + r2[2] - r0[0] - r1[1], 0));
    q = quat((r1[0] - r0[1]) / s, (r0[2] + r2[0]) / s, (r1[2] + r2[1]) / s, s / 4);
  }
  // Take w ≥ 0, so the angle is in [0, π].
  if (q.w < 0) q = quat(-q.w, -q.x, -q.y, -q.z);
  const sinHalf = length(vec3(q.x, q.y, q.z));
  const angle = 2 * Math.atan2(sinHalf, q.w);
  const axis = sinHalf > 0 ? vec3(q.x / sinHalf, q.y / sinHalf, q.z / sinHalf) : Z_AXIS;
  return { axis, angle, rotation: fromAxisAngle(axis, angle) };
}
