import type { ChapterParts } from '../manifest';
import { leftFraming } from './framing';
import { LeftControls } from './LeftControls';
import { LeftReadouts } from './LeftReadouts';
import { LeftScene } from './LeftScene';
import { LeftText } from './LeftText';

/** The left chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: LeftScene,
  framing: leftFraming,
  Controls: LeftControls,
  Readouts: LeftReadouts,
  Text: LeftText,
};
