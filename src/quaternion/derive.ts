/**
 * derive(params): every number the scenes and readouts show, from the user's choices.
 * The data flow is one way (DESIGN.md, Architecture): store → derive → scene and readouts.
 * Scenes draw what this returns and compute no quaternion of their own.
 */
import { type SpecialFrame, specialFrame } from './frames';
import { fromPolar } from './polar';
import { inv, mul, type Quat, vectorPart } from './quat';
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

/** Everything derived from GeometryParams. */
export interface Derived {
  readonly n: Vec3;
  readonly m: Vec3;
  readonly q: Quat;
  readonly p: Quat;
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
  /** q's special frame (q along +z, p with x = 0). */
  readonly qFrame: SpecialFrame;
}

/** Half-height that holds a trace whose component along the axis is a cos t + b sin t. */
function halfHeightFor(a: number, b: number): number {
  return Math.max(Math.hypot(a, b), 0.05) * 1.15 + 0.1;
}

/**
 * Derives the products, cylinders and frames from the user's choices.
 * Precondition: n and m are non-zero (the store guarantees it); otherwise a RangeError.
 */
export function derive(params: GeometryParams): Derived {
  const n = normalizeVec3(params.n, 'axis of q');
  const m = normalizeVec3(params.m, 'axis of p');
  const q = fromPolar(n, params.phi);
  const p = fromPolar(m, params.theta);
  const qp = mul(q, p);
  const vp = vectorPart(p);
  const vq = vectorPart(q);
  const vqp = vectorPart(qp);
  // Along n, vec(qp) has the component cos φ (vec p·n) + p₀ sin φ (from geometry 1).
  const leftCylinder: CylinderShape = {
    axis: n,
    radius: distanceToAxis(vp, n),
    halfHeight: halfHeightFor(dot(vp, n), p.w),
  };
  const rightCylinder: CylinderShape = {
    axis: m,
    radius: distanceToAxis(vq, m),
    halfHeight: halfHeightFor(dot(vq, m), q.w),
  };
  return {
    n,
    m,
    q,
    p,
    qInv: inv(q),
    qp,
    leftCylinder,
    rightCylinder,
    qpDistanceToN: distanceToAxis(vqp, n),
    qpDistanceToM: distanceToAxis(vqp, m),
    qFrame: specialFrame(q, p),
  };
}
