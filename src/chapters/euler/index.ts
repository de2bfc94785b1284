import { defineChapter } from '../manifest';
import { eulerState } from './state';

/**
 * Euler angles and gimbal lock (DESIGN.md, item 14), beyond the article: one orientation as
 * three turns in a named order, drawn as three nested gimbal rings; at the lock two rings line
 * up and a degree of freedom is lost, while the quaternion passes through it smoothly.
 */
export default defineChapter({
  id: 'euler',
  meta: {
    en: {
      title: 'Euler angles and gimbal lock',
      tab: 'Euler angles',
      short: 'three turns, three rings, and where two line up',
      cite: 'beyond the article',
    },
    ru: {
      title: 'Углы Эйлера и складывание рамок',
      tab: 'Углы Эйлера',
      short: 'три поворота, три рамки и где две из них совпадают',
      cite: 'за пределами статьи',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.euler.alt',
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  state: eulerState,
  plays: [],
});
