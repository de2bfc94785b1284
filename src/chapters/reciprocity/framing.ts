import { LEFT_ACTION, RIGHT_ACTION } from '../../scene/ActionTraces';
import { type ChapterFraming, cylindersFraming } from '../../scene/framing';

/** q, p, qp and both axes apart, and both ellipses through qp (φ and θ turning) broadside. */
export const reciprocityFraming: ChapterFraming = cylindersFraming([
  { action: LEFT_ACTION, cylinder: (d) => d.leftCylinder },
  { action: RIGHT_ACTION, cylinder: (d) => d.rightCylinder },
]);
