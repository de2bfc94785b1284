import { defineChapter } from '../manifest';

/** Right multiplication, §6 (6.19)–(6.23): p acts on q, and qp runs on the cylinder about m. */
export default defineChapter({
  id: 'right',
  meta: {
    en: { title: 'Right multiplication', short: 'p acts on q', cite: '§6, (6.19)–(6.23)' },
    ru: { title: 'Умножение справа', short: 'p действует на q', cite: '§6, (6.19)–(6.23)' },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.right.alt',
  frames: { offered: ['world', 'q', 'p'], opensIn: 'world' },
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  flat: { product: 'qp', traces: ['right'] },
});
