import { defineChapter } from '../manifest';
import { sphereState } from './state';

/**
 * The 3-sphere (beyond the article, DESIGN.md item 11): unit quaternions projected from −1, the
 * Hopf fibre on which qp runs as φ plays, a field of linked fibres, and the 2+2 turn beside it.
 */
export default defineChapter({
  id: 'sphere',
  meta: {
    en: {
      title: 'The 3-sphere',
      short: 'S³ from −1: Hopf circles',
      cite: 'beyond the article',
    },
    ru: {
      title: 'Трёхмерная сфера',
      tab: 'Сфера S³',
      short: 'S³ из −1: окружности Хопфа',
      cite: 'за пределами статьи',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.sphere.alt',
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  state: sphereState,
  flat: { product: 'qp', traces: ['left'] },
});
