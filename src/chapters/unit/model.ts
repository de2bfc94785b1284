/**
 * What the unit chapter shows as numbers: q and −q as points of the unit ball with their
 * scalar parts, the rotation each makes, and the product each gives. From the derived
 * geometry and core functions only; memoised per Derived object.
 */
import {
  type BallPoint,
  conj as conjugate,
  type Derived,
  dot,
  neg,
  type Quat,
  sandwichProduct,
  toBallPoint,
  vectorPart,
} from '../../quaternion';

export interface UnitView {
  readonly ball: BallPoint;
  readonly negBall: BallPoint;
  /**
   * −q̄ = −q₀ + vec q: the other quaternion over q's point of the ball (the other sign of q₀).
   * It is not −q, which sits at the opposite point; it makes the inverse rotation, by −2φ.
   */
  readonly otherSign: Quat;
  /** (−q̄) p (−q̄)⁻¹: vec p turned by −2φ about n. */
  readonly otherSignConj: Quat;
  /** vec q · n = sin φ: the signed position of q along the diameter through n. */
  readonly alongN: number;
  /** q p q⁻¹ and (−q) p (−q)⁻¹, each as two Hamilton products. */
  readonly conj: Quat;
  readonly negConj: Quat;
  /** The largest component difference of the two rotations: 0 to rounding. */
  readonly conjDifference: number;
  /** qp and (−q) p. */
  readonly qp: Quat;
  readonly negQp: Quat;
  /** The largest component of qp + (−q) p: 0 to rounding, because (−q) p = −qp. */
  readonly productSum: number;
}

/** max |a_k − s·b_k| over the four components. */
function largest(a: Quat, b: Quat, s: number): number {
  return Math.max(
    Math.abs(a.w - s * b.w),
    Math.abs(a.x - s * b.x),
    Math.abs(a.y - s * b.y),
    Math.abs(a.z - s * b.z),
  );
}

const cache = new WeakMap<Derived, UnitView>();

/** The chapter's numbers for the derived geometry `d`. */
export function unitView(d: Derived): UnitView {
  const cached = cache.get(d);
  if (cached) return cached;
  const conj = sandwichProduct(d.q, d.p);
  const negConj = sandwichProduct(d.negQ, d.p);
  const otherSign = neg(conjugate(d.q));
  const view: UnitView = {
    ball: toBallPoint(d.q),
    negBall: toBallPoint(d.negQ),
    otherSign,
    otherSignConj: sandwichProduct(otherSign, d.p),
    alongN: dot(vectorPart(d.q), d.n),
    conj,
    negConj,
    conjDifference: largest(conj, negConj, 1),
    qp: d.qp,
    negQp: d.negQp,
    productSum: largest(d.qp, d.negQp, -1),
  };
  cache.set(d, view);
  return view;
}

/** "+" or "−" for a sign, as a person reads it. */
export function signText(sign: 1 | -1): string {
  return sign < 0 ? '\u2212' : '+';
}
