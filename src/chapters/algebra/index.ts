import { defineChapter } from '../manifest';
import { algebraState } from './state';

/** Algebra (§4–5): the table of i, j, k, the rotated basis, and the product formula (5.2). */
export default defineChapter({
  id: 'algebra',
  meta: {
    en: { title: 'Algebra', short: 'i, j, k and the product formula', cite: '§4–5, (4.1)–(5.6)' },
    ru: { title: 'Алгебра', short: 'i, j, k и формула произведения', cite: '§4–5, (4.1)–(5.6)' },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.algebra.alt',
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  state: algebraState,
  flat: { product: 'qp', traces: ['left'] },
  follows: ['product'],
});
