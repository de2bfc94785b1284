import { rotate, scale, vectorPart } from '../../quaternion';
import { RIGHT_ACTION } from '../../scene/ActionTraces';
import { chosenFrame } from '../../scene/framePick';
import {
  type ChapterFraming,
  cylinderRims,
  framingOf,
  turnedPose,
  wholeCurve,
} from '../../scene/framing';

/** q, p, qp and the two axes apart, and the ellipse qp runs on as θ turns seen broadside. */
export const rightFraming: ChapterFraming = {
  spec: (d, s) => {
    const r = chosenFrame(d, s);
    const reach = d.rightCylinder.halfHeight + 0.25;
    const pose = turnedPose(r, {
      arrows: [vectorPart(d.q), vectorPart(d.p), vectorPart(d.qp), d.n, d.m],
      traces: [wholeCurve(RIGHT_ACTION, d)],
    });
    const ends = [scale(d.m, reach), scale(d.m, -reach), ...cylinderRims(d.rightCylinder)];
    return framingOf(
      [pose],
      ends.map((v) => rotate(r, v)),
    );
  },
};
