/**
 * The matrix forms of the current q and p, and the differences that show the two ways of
 * computing agree. Everything comes from the core; this only gathers it, once per change.
 */
import {
  applyMatrix3,
  axisAngleMatrix,
  type Complex,
  type ComplexMatrix2,
  type ComponentOrder,
  type Derived,
  detComplex2,
  length,
  type Matrix3,
  type Matrix4,
  maxEntryDifference,
  mulComplexMatrix2,
  mulMatrix4,
  sub,
  toComplex2,
  toMatrix3,
  toReal4,
  type Vec3,
  vectorPart,
} from '../../quaternion';

export interface MatrixForms {
  /** The rotation angle α = 2φ of M(n, α). */
  readonly alpha: number;
  /** The preamble's M(n, 2φ), entry by entry, and the same rotation from q. */
  readonly preamble: Matrix3;
  readonly fromQ: Matrix3;
  readonly rotationDifference: number;
  /** M·vec p and vec(q p q⁻¹): the matrix rotates as the conjugation does. */
  readonly rotatedP: Vec3;
  readonly conjugatedP: Vec3;
  readonly applyDifference: number;
  /** The 2×2 complex forms (6.4–6.5), the product of q's and p's, and qp's own. */
  readonly complexQ: ComplexMatrix2;
  readonly complexP: ComplexMatrix2;
  readonly complexProduct: ComplexMatrix2;
  readonly complexQp: ComplexMatrix2;
  readonly complexDifference: number;
  /** det of q's 2×2 form: |q|² = 1. */
  readonly detQ: Complex;
  /** The 4×4 real forms (6.6), likewise. */
  readonly realQ: Matrix4;
  readonly realP: Matrix4;
  readonly realProduct: Matrix4;
  readonly realQp: Matrix4;
  readonly realDifference: number;
}

const cache = new WeakMap<Derived, MatrixForms>();

/** The forms for the derived state with quaternion angle φ (α = 2φ). */
export function matrixForms(d: Derived, phi: number): MatrixForms {
  const hit = cache.get(d);
  if (hit && hit.alpha === 2 * phi) return hit;
  const alpha = 2 * phi;
  const preamble = axisAngleMatrix(d.n, alpha);
  const fromQ = toMatrix3(d.q);
  const rotatedP = applyMatrix3(preamble, vectorPart(d.p));
  const conjugatedP = vectorPart(d.qpqInv);
  const complexQ = toComplex2(d.q);
  const complexP = toComplex2(d.p);
  const complexProduct = mulComplexMatrix2(complexQ, complexP);
  const complexQp = toComplex2(d.qp);
  const realQ = toReal4(d.q);
  const realP = toReal4(d.p);
  const realProduct = mulMatrix4(realQ, realP);
  const realQp = toReal4(d.qp);
  const forms: MatrixForms = {
    alpha,
    preamble,
    fromQ,
    rotationDifference: maxEntryDifference(preamble, fromQ),
    rotatedP,
    conjugatedP,
    applyDifference: length(sub(rotatedP, conjugatedP)),
    complexQ,
    complexP,
    complexProduct,
    complexQp,
    complexDifference: maxEntryDifference(complexProduct, complexQp),
    detQ: detComplex2(complexQ),
    realQ,
    realP,
    realProduct,
    realQp,
    realDifference: maxEntryDifference(realProduct, realQp),
  };
  cache.set(d, forms);
  return forms;
}

/** The positions, w-first (w = 0, x = 1, y = 2, z = 3), of the components in each order. */
const ORDER_INDICES: Readonly<
  Record<ComponentOrder, readonly [0 | 1 | 2 | 3, 0 | 1 | 2 | 3, 0 | 1 | 2 | 3, 0 | 1 | 2 | 3]>
> = {
  wxyz: [0, 1, 2, 3],
  xyzw: [1, 2, 3, 0],
};

/**
 * A 4×4 matrix that acts on components w-first, with its rows and columns rewritten in `order`:
 * entry (r, c) is m's entry for the components that `order` puts at r and c. For xyzw this is
 * P m Pᵀ with P the permutation (w, x, y, z) → (x, y, z, w), so that it takes p's components
 * w-last to (m p)'s w-last, and products of such matrices keep their meaning.
 */
export function inOrder(m: Matrix4, order: ComponentOrder): Matrix4 {
  if (order === 'wxyz') return m;
  const at = ORDER_INDICES[order];
  const row = (r: 0 | 1 | 2 | 3) => {
    const source = m[at[r]];
    return [source[at[0]], source[at[1]], source[at[2]], source[at[3]]] as const;
  };
  return [row(0), row(1), row(2), row(3)];
}
