/**
 * The numbers of the right action (DESIGN.md geometry 2), composed from the core only: the
 * three terms of vec(qp) as θ runs, and the same product in p's special frame (6.21)–(6.23).
 */
import {
  absComplex,
  argComplex,
  cross,
  type Derived,
  dot,
  type Quat,
  splitTwoPlusTwo,
  turnQuat,
  type Vec3,
  vectorPart,
  wrapAngle,
} from '../../quaternion';

/** Below this, vec q⊥m counts as zero: there is nothing perpendicular to m to turn. */
export const ZERO_RADIUS = 1e-4;

/** vec(qp) = cos θ·vec q + sin θ·(vec q × m) + q₀ sin θ·m, term by term. */
export interface RightActionTerms {
  /** cos θ = p₀. */
  readonly cosTheta: number;
  /** sin θ = vec p · m. */
  readonly sinTheta: number;
  readonly vq: Vec3;
  readonly vqCrossM: Vec3;
  /** q₀ sin θ, the coefficient of m. */
  readonly q0SinTheta: number;
  readonly m: Vec3;
  /** The sum of the three terms: vec(qp), read from the product itself. */
  readonly vqp: Vec3;
}

/** The three terms of vec(qp) seen as p acting on q from the right. */
export function rightActionTerms(d: Derived): RightActionTerms {
  const vq = vectorPart(d.q);
  const sinTheta = dot(vectorPart(d.p), d.m);
  return {
    cosTheta: d.p.w,
    sinTheta,
    vq,
    vqCrossM: cross(vq, d.m),
    q0SinTheta: d.q.w * sinTheta,
    m: d.m,
    vqp: vectorPart(d.qp),
  };
}

/** q, p and qp in p's special frame (m along +z, n in the yz-plane with y ≥ 0). */
export interface RightFrameForm {
  readonly q: Quat;
  readonly p: Quat;
  readonly qp: Quat;
  /** q = |q₀₃| e^{kφ₀₃} + j q₂ (6.21): the modulus and angle of q₀ + k q₃, and q₂. */
  readonly q03Modulus: number;
  readonly q03Angle: number;
  readonly q2: number;
  /** p = e^{kθ} (6.22): θ read back from p in this frame, in (−π, π]. */
  readonly theta: number;
  /**
   * The angle in the (x, y) plane from vec q⊥m to vec(qp)⊥m, in (−π, π]: −θ, wrapped, for
   * every q (6.23). Null when vec q⊥m is shorter than ZERO_RADIUS: then it has no direction.
   */
  readonly turn: number | null;
}

/** The right action written in p's special frame, as the article does in (6.21)–(6.23). */
export function rightFrameForm(d: Derived): RightFrameForm {
  const r = d.pFrame.rotation;
  const q = turnQuat(r, d.q);
  const p = turnQuat(r, d.p);
  const qp = turnQuat(r, d.qp);
  const qPlanes = splitTwoPlusTwo(q);
  const qpPlanes = splitTwoPlusTwo(qp);
  const turn =
    absComplex(qPlanes.xy) < ZERO_RADIUS
      ? null
      : wrapAngle(argComplex(qpPlanes.xy) - argComplex(qPlanes.xy));
  return {
    q,
    p,
    qp,
    q03Modulus: absComplex(qPlanes.wz),
    q03Angle: argComplex(qPlanes.wz),
    q2: q.y,
    theta: argComplex(splitTwoPlusTwo(p).wz),
    turn,
  };
}

/** Which sentence a degenerate right cylinder needs, if any. */
export type RightDegeneracy = 'none' | 'qIsScalar' | 'qAlongM';

/** vec q = 0 (q = ±1), or vec q along m: either way the cylinder has become its axis line. */
export function rightDegeneracy(d: Derived): RightDegeneracy {
  if (d.rightCylinder.radius >= ZERO_RADIUS) return 'none';
  const vq = vectorPart(d.q);
  return dot(vq, vq) < ZERO_RADIUS * ZERO_RADIUS ? 'qIsScalar' : 'qAlongM';
}
