import type { Chapter } from '../types';
import { MatricesControls } from './MatricesControls';
import { MatricesFigure } from './MatricesFigure';
import { MatricesReadouts } from './MatricesReadouts';
import { MatricesText } from './MatricesText';
import './matrices.css';

/** Matrices (preamble, (6.4)–(6.6)): three matrix forms of q, live, checked against the product. */
export const matricesChapter: Chapter = {
  id: 'matrices',
  title: 'chapter.matrices.title',
  short: 'chapter.matrices.short',
  cite: 'chapter.matrices.cite',
  sceneAlt: 'chapter.matrices.alt',
  Figure: MatricesFigure,
  Controls: MatricesControls,
  Readouts: MatricesReadouts,
  Text: MatricesText,
};
