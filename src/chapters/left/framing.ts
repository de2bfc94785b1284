import { LEFT_ACTION } from '../../scene/ActionTraces';
import { type ChapterFraming, cylindersFraming } from '../../scene/framing';

/** q, p, qp and the two axes apart, and the ellipse qp runs on as φ turns seen broadside. */
export const leftFraming: ChapterFraming = cylindersFraming([
  { action: LEFT_ACTION, cylinder: (d) => d.leftCylinder },
]);
