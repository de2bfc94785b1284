import type { Chapter } from '../types';
import { RightControls } from './RightControls';
import { RightReadouts } from './RightReadouts';
import { RightScene } from './RightScene';
import { RightText } from './RightText';
import './right.css';

/** Right multiplication, §6 (6.19)–(6.23): p acts on q, and qp runs on the cylinder about m. */
export const rightChapter: Chapter = {
  id: 'right',
  title: 'chapter.right.title',
  short: 'chapter.right.short',
  cite: 'chapter.right.cite',
  sceneAlt: 'chapter.right.alt',
  Scene: RightScene,
  Controls: RightControls,
  Readouts: RightReadouts,
  Text: RightText,
};
