/** The matrix forms of a quaternion from §6: the 2×2 complex form (6.4–6.5) and the 4×4 real one (6.6). */
import { type Complex, complex, conjComplex, negComplex } from './complex';
import type { Quat } from './quat';

/** A 2×2 complex matrix as two rows. */
export type ComplexMatrix2 = readonly [readonly [Complex, Complex], readonly [Complex, Complex]];

/** A 4×4 real matrix as four rows. */
export type Matrix4 = readonly [
  readonly [number, number, number, number],
  readonly [number, number, number, number],
  readonly [number, number, number, number],
  readonly [number, number, number, number],
];

/**
 * The 2×2 complex form (6.5): [[a, −b̄], [b, ā]] with a = q₀ + i q₂ and b = q₁ + i q₃, as the
 * article writes it. It is a homomorphism: toComplex2(p)·toComplex2(q) = toComplex2(pq), and its
 * determinant is |q|².
 */
export function toComplex2(q: Quat): ComplexMatrix2 {
  const a = complex(q.w, q.y);
  const b = complex(q.x, q.z);
  return [
    [a, negComplex(conjComplex(b))],
    [b, conjComplex(a)],
  ];
}

/**
 * The 4×4 real form (6.6): the matrix of left multiplication by q, so that
 * toReal4(q)·(p₀, p₁, p₂, p₃)ᵀ = qp, and toReal4(q)·toReal4(p) = toReal4(qp).
 */
export function toReal4(q: Quat): Matrix4 {
  const { w, x, y, z } = q;
  return [
    [w, -x, -y, -z],
    [x, w, -z, y],
    [y, z, w, -x],
    [z, -y, x, w],
  ];
}

/** The product of two 2×2 complex matrices. */
export function mulComplexMatrix2(a: ComplexMatrix2, b: ComplexMatrix2): ComplexMatrix2 {
  const m = (u: Complex, v: Complex) =>
    complex(u.re * v.re - u.im * v.im, u.re * v.im + u.im * v.re);
  const s = (u: Complex, v: Complex) => complex(u.re + v.re, u.im + v.im);
  return [
    [s(m(a[0][0], b[0][0]), m(a[0][1], b[1][0])), s(m(a[0][0], b[0][1]), m(a[0][1], b[1][1]))],
    [s(m(a[1][0], b[0][0]), m(a[1][1], b[1][0])), s(m(a[1][0], b[0][1]), m(a[1][1], b[1][1]))],
  ];
}

/** The product of two 4×4 real matrices. */
export function mulMatrix4(a: Matrix4, b: Matrix4): Matrix4 {
  const row = (i: 0 | 1 | 2 | 3) => {
    const r = a[i];
    const c = (j: 0 | 1 | 2 | 3) =>
      r[0] * b[0][j] + r[1] * b[1][j] + r[2] * b[2][j] + r[3] * b[3][j];
    return [c(0), c(1), c(2), c(3)] as const;
  };
  return [row(0), row(1), row(2), row(3)];
}

/** The first column of a 4×4 matrix as a quaternion: toReal4(q) maps 1 to q. */
export function quatFromReal4(m: Matrix4): Quat {
  return { w: m[0][0], x: m[1][0], y: m[2][0], z: m[3][0] };
}
