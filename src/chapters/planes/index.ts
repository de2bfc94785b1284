import { defineChapter } from '../manifest';

/**
 * 2+2 planes, §6 (6.7)–(6.8), (6.18): the (w, z) and (x, y) parts of q, p and qp, drawn flat
 * below the 3D view of the same state. In the q-frame both planes of qp turn by φ.
 */
export default defineChapter({
  id: 'planes',
  meta: {
    en: {
      title: '2+2 planes',
      short: 'the (w,z) and (x,y) planes',
      cite: '§6, (6.7)–(6.8), (6.18)',
    },
    ru: {
      title: 'Плоскости 2+2',
      short: 'плоскости (w,z) и (x,y)',
      cite: '§6, (6.7)–(6.8), (6.18)',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.planes.alt',
  // It opens in the q-frame, where (6.18) is seen directly: both planes of qp turn by φ.
  frames: { offered: ['world', 'q', 'p'], opensIn: 'q' },
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  flat: { product: 'qp', traces: ['left'] },
});
