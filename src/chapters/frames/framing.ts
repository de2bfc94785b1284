import { FRAME_STEP_COUNT, vectorPart } from '../../quaternion';
import { LEFT_ACTION } from '../../scene/ActionTraces';
import { type ChapterFraming, framingOf, turnedPose, wholeCurve } from '../../scene/framing';
import { framesRotation, targetOf } from './model';

/**
 * One view for every step towards the chosen frame: q, p, qp and the axes apart at each of
 * the four poses, the ellipse of qp broadside. So the camera stays while the steps turn the
 * scene, and a step is seen as a turn about a still axis.
 */
export const framesFraming: ChapterFraming = {
  spec: (d, s) => {
    const pose = {
      arrows: [vectorPart(d.q), vectorPart(d.p), vectorPart(d.qp), d.n, d.m],
      traces: [wholeCurve(LEFT_ACTION, d)],
    };
    const frame = targetOf(s.frame);
    return framingOf(
      Array.from({ length: FRAME_STEP_COUNT + 1 }, (_, frameStep) =>
        turnedPose(framesRotation(d, { frame, frameStep }), pose),
      ),
    );
  },
};
