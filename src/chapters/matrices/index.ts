import { defineChapter } from '../manifest';

/** Matrices (preamble, (6.4)–(6.6)): three matrix forms of q, live, checked against the product. */
export default defineChapter({
  id: 'matrices',
  meta: {
    en: { title: 'Matrices', short: 'the same product as matrices', cite: 'preamble, (6.4)–(6.6)' },
    ru: {
      title: 'Матрицы',
      short: 'то же произведение в матрицах',
      cite: 'преамбула, (6.4)–(6.6)',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.matrices.alt',
  parts: () => import('./parts').then((m) => m.parts),
  follows: ['product'],
});
