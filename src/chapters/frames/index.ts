import type { Chapter } from '../types';
import { FramesControls } from './FramesControls';
import { FramesFigure } from './FramesFigure';
import { FramesReadouts } from './FramesReadouts';
import { FramesScene } from './FramesScene';
import { FramesText } from './FramesText';
import './frames.css';

/**
 * Special frames, §6 (6.9)–(6.18): the article's three turns of space, made one at a time,
 * with the table in which the zeros appear and the simple forms the product takes at the end.
 */
export const framesChapter: Chapter = {
  id: 'frames',
  title: 'chapter.frames.title',
  short: 'chapter.frames.short',
  cite: 'chapter.frames.cite',
  sceneAlt: 'chapter.frames.alt',
  Scene: FramesScene,
  Figure: FramesFigure,
  Controls: FramesControls,
  Readouts: FramesReadouts,
  Text: FramesText,
};
