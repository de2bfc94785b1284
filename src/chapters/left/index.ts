import { defineChapter } from '../manifest';

/** Left multiplication, §6 (6.16)–(6.18): q acts on p, and qp runs on the cylinder about n. */
export default defineChapter({
  id: 'left',
  meta: {
    en: { title: 'Left multiplication', short: 'q acts on p', cite: '§6, (6.16)–(6.18)' },
    ru: { title: 'Умножение слева', short: 'q действует на p', cite: '§6, (6.16)–(6.18)' },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'app.sceneAlt',
  frames: { offered: ['world', 'q', 'p'], opensIn: 'world' },
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  flat: { product: 'qp', traces: ['left'] },
});
