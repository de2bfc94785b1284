import type { ChapterParts } from '../manifest';
import { LeftControls } from './LeftControls';
import { LeftReadouts } from './LeftReadouts';
import { LeftText } from './LeftText';

/** The left chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Controls: LeftControls,
  Readouts: LeftReadouts,
  Text: LeftText,
};
