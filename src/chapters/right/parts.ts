import type { ChapterParts } from '../manifest';
import { rightFraming } from './framing';
import { RightControls } from './RightControls';
import { RightReadouts } from './RightReadouts';
import { RightScene } from './RightScene';
import { RightText } from './RightText';
import './right.css';

/** The right chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: RightScene,
  framing: rightFraming,
  Controls: RightControls,
  Readouts: RightReadouts,
  Text: RightText,
};
