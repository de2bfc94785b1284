import type { ChapterParts } from '../manifest';
import { RightControls } from './RightControls';
import { RightReadouts } from './RightReadouts';
import { RightText } from './RightText';
import './right.css';

/** The right chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Controls: RightControls,
  Readouts: RightReadouts,
  Text: RightText,
};
