import { defineChapter } from '../manifest';
import { rotationState } from './state';

/** Rotation q p q⁻¹, §6 (6.24)–(6.29): the cone, the circle, the two steps and the double angle. */
export default defineChapter({
  id: 'rotation',
  meta: {
    en: {
      title: 'Rotation q p q⁻¹',
      short: 'the cone and the double angle',
      cite: '§6, (6.24)–(6.29)',
    },
    ru: { title: 'Поворот q p q⁻¹', short: 'конус и двойной угол', cite: '§6, (6.24)–(6.29)' },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.rotation.alt',
  sceneAltPassive: 'chapter.rotation.altPassive',
  frames: { offered: ['world', 'q'], opensIn: 'world' },
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  state: rotationState,
  flat: { product: 'qpq⁻¹', traces: ['conjugation'] },
  follows: ['sense'],
});
