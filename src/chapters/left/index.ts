import type { Chapter } from '../types';
import { LeftControls } from './LeftControls';
import { LeftReadouts } from './LeftReadouts';
import { LeftScene } from './LeftScene';
import { LeftText } from './LeftText';

/** Left multiplication, §6 (6.16)–(6.18): q acts on p, and qp runs on the cylinder about n. */
export const leftChapter: Chapter = {
  id: 'left',
  title: 'chapter.left.title',
  short: 'chapter.left.short',
  cite: 'chapter.left.cite',
  sceneAlt: 'app.sceneAlt',
  Scene: LeftScene,
  Controls: LeftControls,
  Readouts: LeftReadouts,
  Text: LeftText,
};
