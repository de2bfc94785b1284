import type { ChapterParts } from '../manifest';
import { FramesControls } from './FramesControls';
import { FramesFigure } from './FramesFigure';
import { FramesReadouts } from './FramesReadouts';
import { FramesText } from './FramesText';
import './frames.css';

/** The frames chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: FramesFigure,
  Controls: FramesControls,
  Readouts: FramesReadouts,
  Text: FramesText,
};
