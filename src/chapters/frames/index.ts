import { defineChapter } from '../manifest';
import { framesState } from './state';

/**
 * Special frames, §6 (6.9)–(6.18): the article's three turns of space, made one at a time,
 * with the table in which the zeros appear and the simple forms the product takes at the end.
 */
export default defineChapter({
  id: 'frames',
  meta: {
    en: {
      title: 'Special frames',
      short: 'three turns that simplify everything',
      cite: '§6, (6.9)–(6.18)',
    },
    ru: {
      title: 'Специальные системы координат',
      tab: 'Системы q и p',
      short: 'три поворота, которые всё упрощают',
      cite: '§6, (6.9)–(6.18)',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.frames.alt',
  frames: { offered: ['world', 'q', 'p'], opensIn: 'world' },
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  state: framesState,
  flat: { product: 'qp', traces: ['left'] },
});
