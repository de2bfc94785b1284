import type { ChapterParts } from '../manifest';
import { FramesControls } from './FramesControls';
import { FramesFigure } from './FramesFigure';
import { FramesReadouts } from './FramesReadouts';
import { FramesScene } from './FramesScene';
import { FramesText } from './FramesText';
import { framesFraming } from './framing';
import './frames.css';

/** The frames chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: FramesScene,
  framing: framesFraming,
  Figure: FramesFigure,
  Controls: FramesControls,
  Readouts: FramesReadouts,
  Text: FramesText,
};
