/**
 * Reading a rotation back from its 3×3 matrix (the inverse of toMatrix3), with the checks that
 * tell a rotation from a matrix that only looks like one: orthonormal columns and det = +1.
 */
import { type Quat, quat } from './quat';
import type { Matrix3 } from './rotation';
import { ORTHONORMAL_MATRIX } from './tolerances';

/** How far a matrix is from being a rotation. */
export interface MatrixCheck {
  /** The largest |(MᵀM − I)ᵢⱼ|: 0 for orthonormal columns. */
  readonly orthonormalityError: number;
  /** det M: +1 for a rotation, −1 for a reflection (a rotation times a mirror). */
  readonly determinant: number;
}

/** det M, by the rule of Sarrus. */
export function determinant3(m: Matrix3): number {
  const [[a, b, c], [d, e, f], [g, h, i]] = m;
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

/** The largest entry of |MᵀM − I| and det M. Finite entries give finite answers. */
export function checkMatrix3(m: Matrix3): MatrixCheck {
  const [[a, b, c], [d, e, f], [g, h, i]] = m;
  // (MᵀM)ᵢⱼ is the dot product of columns i and j.
  const columns = [
    [a, d, g],
    [b, e, h],
    [c, f, i],
  ] as const;
  let error = 0;
  columns.forEach((u, row) => {
    columns.forEach((v, column) => {
      const columnDot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
      error = Math.max(error, Math.abs(columnDot - (row === column ? 1 : 0)));
    });
  });
  return { orthonormalityError: error, determinant: determinant3(m) };
}

/** True when M is a rotation within ORTHONORMAL_MATRIX: orthonormal and det > 0. */
export function isRotationMatrix(m: Matrix3): boolean {
  const { orthonormalityError, determinant } = checkMatrix3(m);
  return orthonormalityError <= ORTHONORMAL_MATRIX && determinant > 0;
}

/**
 * The unit quaternion q with toMatrix3(q) = M, of the sign that makes its largest component
 * positive (−q is the same rotation). Shepperd's method: the largest of w², x², y², z² is read
 * from the diagonal, the others from sums and differences of the off-diagonal entries divided
 * by it, so no step divides by a small number. Precondition: M is a rotation matrix, or within
 * ORTHONORMAL_MATRIX of one (the result is then normalised: the rotation nearest to M in the
 * sense of this method).
 */
export function fromMatrix3(m: Matrix3): Quat {
  const [[m00, m01, m02], [m10, m11, m12], [m20, m21, m22]] = m;
  const trace = m00 + m11 + m22;
  let q: Quat;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const s = 2 * Math.sqrt(Math.max(0, 1 + trace)); // 4w
    q = quat(s / 4, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s);
  } else if (m00 >= m11 && m00 >= m22) {
    const s = 2 * Math.sqrt(Math.max(0, 1 + m00 - m11 - m22)); // 4x
    q = quat((m21 - m12) / s, s / 4, (m01 + m10) / s, (m02 + m20) / s);
  } else if (m11 >= m22) {
    const s = 2 * Math.sqrt(Math.max(0, 1 - m00 + m11 - m22)); // 4y
    q = quat((m02 - m20) / s, (m01 + m10) / s, s / 4, (m12 + m21) / s);
  } else {
    const s = 2 * Math.sqrt(Math.max(0, 1 - m00 - m11 + m22)); // 4z
    q = quat((m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, s / 4);
  }
  const n = Math.hypot(q.w, q.x, q.y, q.z);
  return quat(q.w / n, q.x / n, q.y / n, q.z / n);
}
