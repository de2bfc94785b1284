import { vectorPart } from '../../quaternion';
import { type ChapterFraming, framingOf } from '../../scene/framing';
import { unitView } from './model';

/**
 * q, p, q p q⁻¹, the axes and qp apart (−q and (−q) p, when shown, lie opposite q and qp), so
 * that showing −q needs no other camera.
 */
export const unitFraming: ChapterFraming = {
  spec: (d) =>
    framingOf([
      {
        arrows: [
          vectorPart(d.q),
          vectorPart(d.p),
          vectorPart(unitView(d).conj),
          d.n,
          d.m,
          vectorPart(d.qp),
        ],
        traces: [],
      },
    ]),
};
