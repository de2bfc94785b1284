import { defineChapter } from '../manifest';
import { unitState } from './state';

/** Unit quaternions, §6 (6.1), (6.31): q as a point of the unit ball (3+1), and q beside −q. */
export default defineChapter({
  id: 'unit',
  meta: {
    en: {
      title: 'Unit quaternions',
      short: 'q as a point of the unit ball',
      cite: '§6, (6.1), (6.31)',
    },
    ru: {
      title: 'Единичные кватернионы',
      short: 'q как точка единичного шара',
      cite: '§6, (6.1), (6.31)',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.unit.alt',
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  state: unitState,
  flat: { product: 'qp', traces: ['left'] },
});
