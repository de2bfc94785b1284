import type { ChapterParts } from '../manifest';
import { rotationFraming } from './framing';
import { RotationControls } from './RotationControls';
import { RotationReadouts } from './RotationReadouts';
import { RotationScene } from './RotationScene';
import { RotationText } from './RotationText';
import './rotation.css';

/** The rotation chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: RotationScene,
  framing: rotationFraming,
  Controls: RotationControls,
  Readouts: RotationReadouts,
  Text: RotationText,
};
