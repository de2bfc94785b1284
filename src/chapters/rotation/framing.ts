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
import { cylinderFor, turnedAxes } from './model';

/** The circle the tip of q p q⁻¹ runs on as φ turns (twice over a full turn of φ). */
const CONJUGATION: CurveSampler = (out, d, from, to, count) =>
  conjugationTraceInto(out, d.n, d.p, from, to, count);

/**
 * q, p, both steps' arrows (p q⁻¹ and q p q⁻¹) and the axes apart, whichever step is shown, so
 * stepping does not move the camera; the circle of q p q⁻¹ broadside. In the passive sense
 * also the turned axes x′, y′, z′ and q⁻¹ p q.
 */
export const rotationFraming: ChapterFraming = {
  spec: (d, s) => {
    const r = chosenFrame(d, s);
    const rims = ([0, 1, 2] as const).flatMap((step) => cylinderRims(cylinderFor(d, step)));
    const turned = turnedAxes(d);
    const passive =
      s.sense === 'passive' ? [turned.x, turned.y, turned.z, vectorPart(d.qInvPq)] : [];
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
            ...passive,
          ],
          traces: [wholeCurve(CONJUGATION, d)],
        }),
      ],
      rims.map((v) => rotate(r, v)),
    );
  },
};
