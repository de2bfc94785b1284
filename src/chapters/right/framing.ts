import { RIGHT_ACTION } from '../../scene/ActionTraces';
import { type ChapterFraming, cylindersFraming } from '../../scene/framing';

/** q, p, qp and the two axes apart, and the ellipse qp runs on as θ turns seen broadside. */
export const rightFraming: ChapterFraming = cylindersFraming([
  { action: RIGHT_ACTION, cylinder: (d) => d.rightCylinder },
]);
