import { vec3, vectorPart } from '../../quaternion';
import { LEFT_ACTION } from '../../scene/ActionTraces';
import { chosenFrame } from '../../scene/framePick';
import { type ChapterFraming, framingOf, turnedPose, wholeCurve } from '../../scene/framing';

/** The unit circle of the (x, y) plane, which the scene draws still: seen broadside too. */
const XY_CIRCLE = Array.from({ length: 24 }, (_, i) =>
  vec3(Math.cos((Math.PI * i) / 12), Math.sin((Math.PI * i) / 12), 0),
);

/** q, p and qp apart, the ellipse of qp as φ turns and the (x, y) circle broadside. */
export const planesFraming: ChapterFraming = {
  spec: (d, s) => {
    const pose = turnedPose(chosenFrame(d, s), {
      arrows: [vectorPart(d.q), vectorPart(d.p), vectorPart(d.qp), d.n],
      traces: [wholeCurve(LEFT_ACTION, d)],
    });
    return framingOf([{ arrows: pose.arrows, traces: [...pose.traces, XY_CIRCLE] }]);
  },
};
