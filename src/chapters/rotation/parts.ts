import type { ChapterParts } from '../manifest';
import { RotationControls } from './RotationControls';
import { RotationReadouts } from './RotationReadouts';
import { RotationText } from './RotationText';
import { StepsFigure } from './StepsFigure';
import './rotation.css';

/** The rotation chapter's two-step planes, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: StepsFigure,
  Controls: RotationControls,
  Readouts: RotationReadouts,
  Text: RotationText,
};
