/**
 * The right action written in p's special frame, as the article does in (6.21)–(6.23). The
 * action's terms and its degenerate cases are the core's (src/quaternion/actions.ts).
 */
import {
  absComplex,
  argComplex,
  type Derived,
  inFrame,
  partAngle,
  type Quat,
  splitTwoPlusTwo,
  wrapAngle,
  ZERO_RADIUS,
} from '../../quaternion';

/** q, p and qp in p's special frame (m along +z, n in the yz-plane with y ≥ 0). */
export interface RightFrameForm {
  readonly q: Quat;
  readonly p: Quat;
  readonly qp: Quat;
  /** q = |q₀₃| e^{kφ₀₃} + j q₂ (6.21): the modulus and angle of q₀ + k q₃, and q₂. */
  readonly q03Modulus: number;
  /** Null when q₀₃ counts as 0 (ZERO_PART): it has no angle. */
  readonly q03Angle: number | null;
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
  const { q, p, qp } = inFrame(d, d.pFrame.rotation);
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
    q03Angle: partAngle(qPlanes.wz),
    q2: q.y,
    theta: argComplex(splitTwoPlusTwo(p).wz),
    turn,
  };
}
