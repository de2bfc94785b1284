import { conjugationTraceInto, rotate, vectorPart } from '../../quaternion';
import type { CurveSampler } from '../../scene/ActionTraces';
import { chosenFrame } from '../../scene/framePick';
import {
  type ChapterFraming,
  cylinderRims,
  framingOf,
  turnedPose,
  wholeCurve,
} from '../../scene/framing';
import { cylinderFor } from './model';

/** The circle the tip of q p q⁻¹ runs on as φ turns (twice over a full turn of φ). */
const CONJUGATION: CurveSampler = (out, d, from, to, count) =>
  conjugationTraceInto(out, d.n, d.p, from, to, count);

/**
 * q, p, both steps' arrows (p q⁻¹ and q p q⁻¹) and the axes apart, whichever step is shown, so
 * stepping does not move the camera; the circle of q p q⁻¹ broadside.
 */
export const rotationFraming: ChapterFraming = {
  spec: (d, s) => {
    const r = chosenFrame(d, s);
    const rims = ([0, 1, 2] as const).flatMap((step) => cylinderRims(cylinderFor(d, step)));
    return framingOf(
      [
        turnedPose(r, {
          arrows: [
            vectorPart(d.q),
            vectorPart(d.p),
            vectorPart(d.pqInv),
            vectorPart(d.qpqInv),
            d.n,
            d.m,
          ],
          traces: [wholeCurve(CONJUGATION, d)],
        }),
      ],
      rims.map((v) => rotate(r, v)),
    );
  },
};
