import { defineChapter } from '../manifest';
import { slerpState } from './state';

/**
 * Slerp, from one orientation to another (DESIGN.md, item 13), beyond the article: the short and
 * the long way round, beside nlerp and the blend of Euler angles, on the ball of rotations and
 * on a die, with the angular speed of each.
 */
export default defineChapter({
  id: 'slerp',
  meta: {
    en: {
      title: 'Slerp: two ways round',
      short: 'beside nlerp and Euler angles',
      cite: 'beyond the article',
    },
    ru: {
      title: 'Slerp: два пути',
      tab: 'Slerp',
      short: 'рядом nlerp и углы Эйлера',
      cite: 'за пределами статьи',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.slerp.alt',
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  state: slerpState,
  plays: ['phi'],
});
