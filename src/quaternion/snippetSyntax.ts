/**
 * What a code snippet is made of (codeSnippets.ts): the libraries, the operations, and numbers
 * written so that they read back exactly.
 */
import type { ProductConvention, RotationSense } from './conventions';
import type { Quat } from './quat';
import type { Vec3 } from './vec3';

export type SnippetLibrary = 'three' | 'gl-matrix' | 'unity' | 'eigen' | 'scipy' | 'glsl';

export const SNIPPET_LIBRARIES: readonly SnippetLibrary[] = Object.freeze([
  'three',
  'gl-matrix',
  'unity',
  'eigen',
  'scipy',
  'glsl',
] as const);

/**
 * What to compute. `product`: q p in Hamilton's sense, or q ⊗ p = Hamilton's p q under JPL.
 * `rotate`: the vector v turned by q (active q v q⁻¹) or seen from the frame q turns (passive
 * q⁻¹ v q); q must be a unit quaternion, as every library assumes. `axisAngle`: the quaternion
 * of the turn by `angle` radians about `axis` (any non-zero length). `slerp`: from q (t = 0) to
 * p (t = 1) by the short way, as three.js, gl-matrix, Eigen, SciPy and our GLSL helper take it
 * (Unity's documentation does not say which way its Slerp goes). Give unit quaternions: SciPy's
 * `from_quat` normalises what it is given, and the others assume a unit q when they rotate.
 */
export type SnippetOperation =
  | {
      readonly kind: 'product';
      readonly q: Quat;
      readonly p: Quat;
      readonly convention?: ProductConvention;
    }
  | { readonly kind: 'rotate'; readonly q: Quat; readonly v: Vec3; readonly sense?: RotationSense }
  | { readonly kind: 'axisAngle'; readonly axis: Vec3; readonly angle: number }
  | { readonly kind: 'slerp'; readonly q: Quat; readonly p: Quat; readonly t: number };

export interface CodeSnippet {
  readonly library: SnippetLibrary;
  readonly language: 'javascript' | 'csharp' | 'cpp' | 'python' | 'glsl';
  /** The whole snippet, imports included, lines joined by '\n'. */
  readonly code: string;
  /** The variable that holds the answer at the end of the snippet. */
  readonly result: string;
}

/**
 * A finite number written so that it reads back exactly: the shortest round-trip decimal.
 * @throws RangeError for NaN or ±∞, which no library's source can spell.
 */
export function formatNumber(x: number): string {
  if (!Number.isFinite(x)) throw new RangeError(`Cannot write ${x} into code: it is not finite.`);
  return String(x);
}

/** The names and result variable that every library's snippet uses for an operation. */
export const RESULT_NAME = Object.freeze({
  product: 'qp',
  rotate: 'rotated',
  axisAngle: 'q',
  slerp: 'mid',
} as const);

/** x, y, z, w: the order of three.js, gl-matrix, Unity, GLSL vec4 and SciPy's default. */
export function xyzw(q: Quat): string {
  return [q.x, q.y, q.z, q.w].map(formatNumber).join(', ');
}

export function xyz(v: Vec3): string {
  return [v.x, v.y, v.z].map(formatNumber).join(', ');
}
