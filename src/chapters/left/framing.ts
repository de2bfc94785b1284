import { rotate, scale, vectorPart } from '../../quaternion';
import { LEFT_ACTION } from '../../scene/ActionTraces';
import { chosenFrame } from '../../scene/framePick';
import {
  type ChapterFraming,
  cylinderRims,
  framingOf,
  turnedPose,
  wholeCurve,
} from '../../scene/framing';

/** q, p, qp and the two axes apart, and the ellipse qp runs on as φ turns seen broadside. */
export const leftFraming: ChapterFraming = {
  spec: (d, s) => {
    const r = chosenFrame(d, s);
    const reach = d.leftCylinder.halfHeight + 0.25;
    const pose = turnedPose(r, {
      arrows: [vectorPart(d.q), vectorPart(d.p), vectorPart(d.qp), d.n, d.m],
      traces: [wholeCurve(LEFT_ACTION, d)],
    });
    const ends = [scale(d.n, reach), scale(d.n, -reach), ...cylinderRims(d.leftCylinder)];
    return framingOf(
      [pose],
      ends.map((v) => rotate(r, v)),
    );
  },
};
