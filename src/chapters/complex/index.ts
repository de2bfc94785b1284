import type { Chapter } from '../types';
import { ComplexControls } from './ComplexControls';
import { ComplexPlane } from './ComplexPlane';
import { ComplexReadouts } from './ComplexReadouts';
import { ComplexText } from './ComplexText';
import './complex.css';

/** Complex numbers (§2): a 2D chapter; the product of two points is (r₁r₂, φ₁ + φ₂). */
export const complexChapter: Chapter = {
  id: 'complex',
  title: 'chapter.complex.title',
  short: 'chapter.complex.short',
  cite: 'chapter.complex.cite',
  sceneAlt: 'chapter.complex.alt',
  Figure: ComplexPlane,
  Controls: ComplexControls,
  Readouts: ComplexReadouts,
  Text: ComplexText,
};
