import { defineChapter } from '../manifest';
import { complexState } from './state';

/** Complex numbers (§2): a 2D chapter; the product of two points is (r₁r₂, φ₁ + φ₂). */
export default defineChapter({
  id: 'complex',
  meta: {
    en: {
      title: 'Complex numbers',
      short: 'multiply two points of the plane',
      cite: '§2, (2.7)–(2.15)',
    },
    ru: {
      title: 'Комплексные числа',
      short: 'умножение точек плоскости',
      cite: '§2, (2.7)–(2.15)',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.complex.alt',
  parts: () => import('./parts').then((m) => m.parts),
  plays: [], // no angle control: φ or θ playing elsewhere pauses here
  state: complexState,
});
