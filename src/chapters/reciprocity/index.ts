import type { Chapter } from '../types';
import { ReciprocityControls } from './ReciprocityControls';
import { ReciprocityReadouts } from './ReciprocityReadouts';
import { ReciprocityScene } from './ReciprocityScene';
import { ReciprocityText } from './ReciprocityText';
import './reciprocity.css';

/** Reciprocity, §6 (6.19)–(6.23): the one product qp lies on the cylinders about n and m at once. */
export const reciprocityChapter: Chapter = {
  id: 'reciprocity',
  title: 'chapter.reciprocity.title',
  short: 'chapter.reciprocity.short',
  cite: 'chapter.reciprocity.cite',
  sceneAlt: 'chapter.reciprocity.alt',
  Scene: ReciprocityScene,
  Controls: ReciprocityControls,
  Readouts: ReciprocityReadouts,
  Text: ReciprocityText,
};
