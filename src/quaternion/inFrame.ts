/**
 * The product seen in a frame: the one place where q, p and qp are turned by a frame's
 * rotation R (q-frame, p-frame, or some of the turns towards one) for the chapters to show.
 */
import type { Derived } from './derive';
import { turnQuat } from './frames';
import type { Quat } from './quat';

/** q, p and qp in the frame turned by R: R a R⁻¹ for each (6.13)–(6.15). */
export interface ProductInFrame {
  readonly q: Quat;
  readonly p: Quat;
  /** R (qp) R⁻¹, which is also (R q R⁻¹)(R p R⁻¹): a turn of space keeps the product. */
  readonly qp: Quat;
}

/**
 * q, p and qp of `d` in the frame turned by `rotation`. Precondition: `rotation` is a unit
 * quaternion (derive's qFrame.rotation or pFrame.rotation, or a partial frame of either).
 * Scalar parts are kept, vector parts turned.
 */
export function inFrame(d: Pick<Derived, 'q' | 'p' | 'qp'>, rotation: Quat): ProductInFrame {
  return { q: turnQuat(rotation, d.q), p: turnQuat(rotation, d.p), qp: turnQuat(rotation, d.qp) };
}
