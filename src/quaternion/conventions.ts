/**
 * The conventions other software uses for the same four numbers (DESIGN.md, item 14), so that
 * a reader can see what their numbers mean here and what ours mean there. The core itself is
 * always Hamilton, w-first, active; these functions translate at the edges.
 *
 * - **Component order**: w-first `(w, x, y, z)` (Eigen's constructor, SciPy with
 *   `scalar_first=True`, most maths texts) or w-last `(x, y, z, w)` (three.js, Unity,
 *   gl-matrix, SciPy's default, our GLSL snippets' vec4). Only how four numbers are read or written
 *   changes, never the quaternion.
 * - **Product**: Hamilton's `ij = k`, or JPL's `i ⊗ j = −k` (some aerospace and robotics
 *   texts). JPL's product is Hamilton's with the factors swapped: `a ⊗ b = b a`. So the same
 *   four numbers composed the same way on paper mean the rotations applied in the other order.
 * - **Active or passive**: rotate the vector (`q v q⁻¹`, what every library above does) or
 *   rotate the frame and ask for the vector's coordinates in it (`q⁻¹ v q`), which is the
 *   active rotation by q⁻¹.
 */
import { type BasisUnit, type SignedUnit, unitProduct } from './basis';
import { fromVector, inv, mul, type Quat, quat, vectorPart } from './quat';
import type { Vec3 } from './vec3';

/** How four numbers are laid out: scalar first `(w, x, y, z)` or scalar last `(x, y, z, w)`. */
export type ComponentOrder = 'wxyz' | 'xyzw';

/** Hamilton's product (ij = k) or JPL's (i ⊗ j = −k, a ⊗ b = Hamilton's b a). */
export type ProductConvention = 'hamilton' | 'jpl';

/** Active: q turns the vector (q v q⁻¹). Passive: q turns the frame (q⁻¹ v q). */
export type RotationSense = 'active' | 'passive';

/** Four numbers in a stated order, as a library stores or prints them. */
export type Components = readonly [number, number, number, number];

/** The four components of q in the given order. */
export function toComponents(q: Quat, order: ComponentOrder): Components {
  return order === 'wxyz' ? [q.w, q.x, q.y, q.z] : [q.x, q.y, q.z, q.w];
}

/**
 * The quaternion whose components, read in `order`, are `values`.
 * @throws RangeError unless there are exactly four finite numbers.
 */
export function fromComponents(values: readonly number[], order: ComponentOrder): Quat {
  if (values.length !== 4 || !values.every(Number.isFinite)) {
    throw new RangeError(
      `A quaternion needs exactly four finite numbers, got [${values.join(', ')}].`,
    );
  }
  const [a = 0, b = 0, c = 0, d = 0] = values;
  return order === 'wxyz' ? quat(a, b, c, d) : quat(d, a, b, c);
}

/**
 * The same four numbers rewritten from one order to the other (the quaternion is unchanged):
 * `(w, x, y, z)` ↔ `(x, y, z, w)`.
 */
export function reorder(values: Components, from: ComponentOrder, to: ComponentOrder): Components {
  return toComponents(fromComponents(values, from), to);
}

/**
 * The product of a and b in the given convention: Hamilton's ab, or JPL's a ⊗ b, which is
 * Hamilton's b a. Both are associative with 1 as the identity; they differ in which factor
 * acts first on a vector (Hamilton: b first; JPL: a first).
 */
export function product(a: Quat, b: Quat, convention: ProductConvention): Quat {
  return convention === 'hamilton' ? mul(a, b) : mul(b, a);
}

/**
 * The sandwich q ∘ p ∘ q⁻¹ (active) or q⁻¹ ∘ p ∘ q (passive), where ∘ is the product of
 * `convention`. Under JPL, q ⊗ p ⊗ q⁻¹ is Hamilton's q⁻¹ p q: the same numbers, active in one
 * convention, are passive in the other.
 * @throws RangeError when q is zero (it has no inverse).
 */
export function sandwich(
  q: Quat,
  p: Quat,
  sense: RotationSense,
  convention: ProductConvention = 'hamilton',
): Quat {
  const qInv = inv(q);
  const [left, right] = sense === 'active' ? [q, qInv] : [qInv, q];
  return product(product(left, p, convention), right, convention);
}

/**
 * The vector v turned by q: active `vec(q v q⁻¹)` turns v by 2φ about q's axis; passive
 * `vec(q⁻¹ v q)` gives v's coordinates in the frame that q turns, which is the active turn by
 * q⁻¹, the other way. Hamilton product. Any non-zero q (its size cancels).
 * @throws RangeError when q is zero.
 */
export function rotateVector(q: Quat, v: Vec3, sense: RotationSense): Vec3 {
  return vectorPart(sandwich(q, fromVector(v), sense));
}

/**
 * The product of two of 1, i, j, k in a convention, for the "does i·j give k?" check:
 * i·j is +k under Hamilton and −k under JPL (every product of two different imaginary units
 * changes sign; squares and products with 1 do not).
 */
export function unitProductIn(
  a: BasisUnit,
  b: BasisUnit,
  convention: ProductConvention,
): SignedUnit {
  return convention === 'hamilton' ? unitProduct(a, b) : unitProduct(b, a);
}

/**
 * Whether q, read in `convention` and `sense`, turns vectors the other way from Hamilton's
 * active `q v q⁻¹`: JPL's active `q ⊗ v ⊗ q⁻¹` and Hamilton's passive `q⁻¹ v q` both do; JPL's
 * passive turns them as Hamilton's active does (the two swaps cancel).
 */
export function turnsInversely(convention: ProductConvention, sense: RotationSense): boolean {
  return (convention === 'jpl') !== (sense === 'passive');
}

/**
 * The quaternion that, in Hamilton's active reading (every library's), turns vectors as q does
 * when read in `convention` and `sense`: q itself, or q⁻¹. For every v,
 * `rotateVector(asHamiltonActive(q, c, s), v, 'active')` is `vec(sandwich(q, v, s, c))`.
 * @throws RangeError when q is zero.
 */
export function asHamiltonActive(
  q: Quat,
  convention: ProductConvention,
  sense: RotationSense,
): Quat {
  const qInv = inv(q);
  return turnsInversely(convention, sense) ? qInv : q;
}
