/**
 * derive(params): every number the scenes and readouts show, from the user's choices.
 * The data flow is one way (DESIGN.md, Architecture): store → derive → scene and readouts.
 * Scenes draw what this returns and compute no quaternion of their own.
 */
import { type SpecialFrame, specialFrame } from './frames';
import { fromPolar } from './polar';
import { conj, fromVector, mul, neg, type Quat, vectorPart } from './quat';
import { distanceToAxis, dot, normalizeVec3, type Vec3 } from './vec3';

/** What the user chose: q = cos φ + n sin φ and p = cos θ + m sin θ. */
export interface GeometryParams {
  /** q's axis; any non-zero vector (it is normalised). */
  readonly n: Vec3;
  /** q's quaternion angle φ, radians. */
  readonly phi: number;
  /** p's axis; any non-zero vector (it is normalised). */
  readonly m: Vec3;
  /** p's quaternion angle θ, radians. */
  readonly theta: number;
}

/** A cylinder about an axis through the origin. */
export interface CylinderShape {
  /** Unit vector along the cylinder. */
  readonly axis: Vec3;
  /** Radius; 0 means the cylinder has shrunk to its axis line. */
  readonly radius: number;
  /** Half the height to draw: enough to hold the whole trace on it. */
  readonly halfHeight: number;
}

/** The cone swept by vec(q p q⁻¹) as φ runs: apex at the origin, axis n (geometry 4). */
export interface ConeShape {
  readonly axis: Vec3;
  /** The radius of the circle the tip runs on: |vec p⊥n|. */
  readonly radius: number;
  /** The height of that circle along n: vec p · n (negative below the origin). */
  readonly height: number;
}

/** Everything derived from GeometryParams. */
export interface Derived {
  /** The unit axes. */
  readonly n: Vec3;
  readonly m: Vec3;
  readonly q: Quat;
  readonly p: Quat;
  /** q⁻¹ = q̄ for a unit q. */
  readonly qInv: Quat;
  /** The product qp. */
  readonly qp: Quat;
  /** The cylinder about n on which vec(qp) runs as φ changes, radius |vec p⊥n| (geometry 1). */
  readonly leftCylinder: CylinderShape;
  /** The cylinder about m on which vec(qp) runs as θ changes, radius |vec q⊥m| (geometry 2). */
  readonly rightCylinder: CylinderShape;
  /** |vec(qp)⊥n|: equal to leftCylinder.radius for every φ. */
  readonly qpDistanceToN: number;
  /** |vec(qp)⊥m|: equal to rightCylinder.radius for every θ. */
  readonly qpDistanceToM: number;
  /** The steps of conjugation (geometry 4): p q⁻¹, then q (p q⁻¹) = q p q⁻¹. */
  readonly pqInv: Quat;
  readonly qpqInv: Quat;
  /** The comparisons: q⁻¹ p turns by −φ and q⁻¹ p q by −2φ. */
  readonly qInvP: Quat;
  readonly qInvPq: Quat;
  readonly cone: ConeShape;
  /** −q and (−q) p: the same rotation as q, a different product. */
  readonly negQ: Quat;
  readonly negQp: Quat;
  /**
   * q's special frame: n along +z, m in the yz-plane with y ≥ 0 (§6). It is built from the axes
   * n and m rather than from vec q and vec p, so it stays still while φ or θ plays, and it is
   * defined at q = ±1 and p = ±1, where vec q or vec p vanishes. Note that its `q` and `p`
   * are the turned axes as pure quaternions; the turned factors are turnQuat(rotation, q).
   */
  readonly qFrame: SpecialFrame;
  /** p's special frame for the reciprocity picture: m along +z, n in the yz-plane. */
  readonly pFrame: SpecialFrame;
}

/** Half-height that holds a trace whose component along the axis is a cos t + b sin t. */
function halfHeightFor(a: number, b: number): number {
  return Math.max(Math.hypot(a, b), 0.05) * 1.15 + 0.1;
}

/**
 * Derives the products, cylinders, cones and frames from the user's choices.
 * Precondition: n and m are non-zero (the store guarantees it); otherwise a RangeError.
 */
export function derive(params: GeometryParams): Derived {
  const n = normalizeVec3(params.n, 'axis of q');
  const m = normalizeVec3(params.m, 'axis of p');
  const q = fromPolar(n, params.phi);
  const p = fromPolar(m, params.theta);
  const qInv = conj(q);
  const qp = mul(q, p);
  const pqInv = mul(p, qInv);
  const vp = vectorPart(p);
  const vq = vectorPart(q);
  const vqp = vectorPart(qp);
  const negQ = neg(q);
  return {
    n,
    m,
    q,
    p,
    qInv,
    qp,
    // Along n, vec(qp) has the component cos φ (vec p·n) + p₀ sin φ (from geometry 1).
    leftCylinder: {
      axis: n,
      radius: distanceToAxis(vp, n),
      halfHeight: halfHeightFor(dot(vp, n), p.w),
    },
    rightCylinder: {
      axis: m,
      radius: distanceToAxis(vq, m),
      halfHeight: halfHeightFor(dot(vq, m), q.w),
    },
    qpDistanceToN: distanceToAxis(vqp, n),
    qpDistanceToM: distanceToAxis(vqp, m),
    pqInv,
    qpqInv: mul(q, pqInv),
    qInvP: mul(qInv, p),
    qInvPq: mul(mul(qInv, p), q),
    cone: { axis: n, radius: distanceToAxis(vp, n), height: dot(vp, n) },
    negQ,
    negQp: mul(negQ, p),
    qFrame: specialFrame(fromVector(n), fromVector(m)),
    pFrame: specialFrame(fromVector(m), fromVector(n)),
  };
}
