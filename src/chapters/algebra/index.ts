import type { Chapter } from '../types';
import { AlgebraControls } from './AlgebraControls';
import { AlgebraReadouts } from './AlgebraReadouts';
import { AlgebraScene } from './AlgebraScene';
import { AlgebraText } from './AlgebraText';
import { UnitTable } from './UnitTable';
import './algebra.css';

/** Algebra (§4–5): the table of i, j, k, the rotated basis, and the product formula (5.2). */
export const algebraChapter: Chapter = {
  id: 'algebra',
  title: 'chapter.algebra.title',
  short: 'chapter.algebra.short',
  cite: 'chapter.algebra.cite',
  sceneAlt: 'chapter.algebra.alt',
  Scene: AlgebraScene,
  Figure: UnitTable,
  Controls: AlgebraControls,
  Readouts: AlgebraReadouts,
  Text: AlgebraText,
};
