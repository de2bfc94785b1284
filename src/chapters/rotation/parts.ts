import type { ChapterParts } from '../manifest';
import { rotationFraming } from './framing';
import { RotationControls } from './RotationControls';
import { RotationReadouts } from './RotationReadouts';
import { RotationScene } from './RotationScene';
import { RotationText } from './RotationText';
import { StepsFigure } from './StepsFigure';
import './rotation.css';

/** The rotation chapter's scene, its two-step planes, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: RotationScene,
  Figure: StepsFigure,
  framing: rotationFraming,
  Controls: RotationControls,
  Readouts: RotationReadouts,
  Text: RotationText,
};
