import { rotate, scale, vectorPart } from '../../quaternion';
import { LEFT_ACTION, RIGHT_ACTION } from '../../scene/ActionTraces';
import { chosenFrame } from '../../scene/framePick';
import {
  type ChapterFraming,
  cylinderRims,
  framingOf,
  turnedPose,
  wholeCurve,
} from '../../scene/framing';

/** q, p, qp and both axes apart, and both ellipses through qp (φ and θ turning) broadside. */
export const reciprocityFraming: ChapterFraming = {
  spec: (d, s) => {
    const r = chosenFrame(d, s);
    const n = d.leftCylinder.halfHeight + 0.25;
    const m = d.rightCylinder.halfHeight + 0.25;
    const pose = turnedPose(r, {
      arrows: [vectorPart(d.q), vectorPart(d.p), vectorPart(d.qp), d.n, d.m],
      traces: [wholeCurve(LEFT_ACTION, d), wholeCurve(RIGHT_ACTION, d)],
    });
    const ends = [
      ...[scale(d.n, n), scale(d.n, -n), scale(d.m, m), scale(d.m, -m)],
      ...cylinderRims(d.leftCylinder),
      ...cylinderRims(d.rightCylinder),
    ];
    return framingOf(
      [pose],
      ends.map((v) => rotate(r, v)),
    );
  },
};
