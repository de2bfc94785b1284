import { defineChapter } from '../manifest';
import { coverState } from './state';

/**
 * q and −q, the double cover (DESIGN.md, item 12), beyond the article: a die turned 720° while
 * q goes once round its circle, the ball of rotations, and the belt trick.
 */
export default defineChapter({
  id: 'cover',
  meta: {
    en: {
      title: 'q and −q: the double cover',
      tab: 'q and −q',
      short: 'a die turns 720° while q goes once round',
      cite: 'beyond the article',
    },
    ru: {
      title: 'q и −q: двойное накрытие',
      tab: 'q и −q',
      short: 'кубик делает два оборота, а q — один круг',
      cite: 'за пределами статьи',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.cover.alt',
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  state: coverState,
  plays: ['phi'],
  flat: { product: 'qpq⁻¹', traces: ['conjugation'] },
});
