/** The numbers of the algebra chapter, from the core, computed once per change. */
import {
  conj,
  type Derived,
  fromAxisAngle,
  fromVector,
  IDENTITY,
  inv,
  length,
  mul,
  normSquared,
  type ProductTerms,
  productTerms,
  type Quat,
  ROTATED_BASIS,
  rotate,
  rotationFromBasis,
  scaleQuat,
  sub,
  type Vec3,
  vectorPart,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
} from '../../quaternion';

const termsCache = new WeakMap<Derived, ProductTerms>();

/** The terms of (5.2) with u = q and v = p. */
export function termsOf(d: Derived): ProductTerms {
  let terms = termsCache.get(d);
  if (!terms) {
    terms = productTerms(d.q, d.p);
    termsCache.set(d, terms);
  }
  return terms;
}

/** The rotation that takes i, j, k to the article's i′, j′, k′ (about 70°). */
export const BASIS_ROTATION = rotationFromBasis(ROTATED_BASIS.i, ROTATED_BASIS.j, ROTATED_BASIS.k);

/** The article's check (4.1.10): i′j′ from the printed numbers, and how far it is from k′. */
export const ARTICLE_CHECK = (() => {
  const product = mul(fromVector(ROTATED_BASIS.i), fromVector(ROTATED_BASIS.j));
  const difference = sub(vectorPart(product), ROTATED_BASIS.k);
  return {
    product,
    /** |i′j′ − k′| over all four components (the scalar part should be 0 too). */
    distance: Math.hypot(product.w, length(difference)),
  };
})();

export interface TurnedBasis {
  readonly turn: number;
  readonly i: Vec3;
  readonly j: Vec3;
  readonly k: Vec3;
  /** i(t) j(t) as a quaternion: k(t), exactly up to rounding. */
  readonly product: Quat;
  readonly distance: number;
}

let lastTurned: TurnedBasis | undefined;

/** i, j, k turned by the fraction `turn` of the way to i′, j′, k′. */
export function turnedBasis(turn: number): TurnedBasis {
  if (lastTurned?.turn === turn) return lastTurned;
  const r = fromAxisAngle(BASIS_ROTATION.axis, turn * BASIS_ROTATION.angle);
  const i = rotate(r, X_AXIS);
  const j = rotate(r, Y_AXIS);
  const k = rotate(r, Z_AXIS);
  const product = mul(fromVector(i), fromVector(j));
  lastTurned = {
    turn,
    i,
    j,
    k,
    product,
    distance: Math.hypot(product.w, length(sub(vectorPart(product), k))),
  };
  return lastTurned;
}

/** (5.3)–(5.6) for a = s·q: the conjugate, the norm, the inverse, and a a⁻¹ = 1. */
export interface InverseCheck {
  readonly a: Quat;
  /** ā (5.3). */
  readonly conjugate: Quat;
  /** a ā = |a|² (5.4). */
  readonly normSquared: number;
  /** a⁻¹ = ā / |a|² (5.5). */
  readonly inverse: Quat;
  /** a a⁻¹ (5.6): 1 up to rounding. */
  readonly product: Quat;
  /** The largest component of a a⁻¹ − 1: how far rounding took the product from 1. */
  readonly miss: number;
}

/** The largest component of a − b. */
function largestDifference(a: Quat, b: Quat): number {
  return Math.max(
    Math.abs(a.w - b.w),
    Math.abs(a.x - b.x),
    Math.abs(a.y - b.y),
    Math.abs(a.z - b.z),
  );
}

/** (5.3)–(5.6) for a = s·q. Precondition: s ≠ 0 (q is a unit quaternion); else a RangeError. */
export function inverseCheck(q: Quat, s: number): InverseCheck {
  const a = scaleQuat(q, s);
  const inverse = inv(a);
  const product = mul(a, inverse);
  return {
    a,
    conjugate: conj(a),
    normSquared: normSquared(a),
    inverse,
    product,
    miss: largestDifference(product, IDENTITY),
  };
}
