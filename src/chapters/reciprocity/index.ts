import { defineChapter } from '../manifest';

/** Reciprocity, §6 (6.19)–(6.23): the one product qp lies on the cylinders about n and m at once. */
export default defineChapter({
  id: 'reciprocity',
  meta: {
    en: { title: 'Reciprocity', short: 'one product, two cylinders', cite: '§6, (6.19)–(6.23)' },
    ru: {
      title: 'Взаимность',
      short: 'одно произведение, два цилиндра',
      cite: '§6, (6.19)–(6.23)',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.reciprocity.alt',
  frames: { offered: ['world', 'q', 'p'], opensIn: 'world' },
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  flat: { product: 'qp', traces: ['left', 'right'] },
});
