import { add, vectorPart } from '../../quaternion';
import { type ChapterFraming, framingOf } from '../../scene/framing';
import { BASIS_ROTATION, termsOf, turnedBasis } from './model';
import { algebraState } from './state';

/**
 * The product view: u, v, uv and [u, v] apart (u₀v lies along v and v₀u along u), every point
 * of the terms laid head to tail in view. The basis view: i′, j′, k′ and the axis apart.
 */
export const algebraFraming: ChapterFraming = {
  rule: (s) => algebraState.of(s).view,
  spec: (d, s) => {
    const a = algebraState.of(s);
    if (a.view === 'basis') {
      const b = turnedBasis(a.turn);
      return framingOf([{ arrows: [b.i, b.j, b.k, BASIS_ROTATION.axis], traces: [] }]);
    }
    const t = termsOf(d);
    const uv = vectorPart(t.sum);
    return framingOf(
      [{ arrows: [vectorPart(d.q), vectorPart(d.p), uv, t.cross], traces: [] }],
      [t.u0v, add(t.u0v, t.v0u), uv],
    );
  },
};
