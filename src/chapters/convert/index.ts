import { defineChapter } from '../manifest';
import { convertState } from './state';

/**
 * The converter (DESIGN.md, item 14), beyond the article: paste a rotation in any form, or a
 * constructor call copied from code, and see it drawn and written in every other form.
 */
export default defineChapter({
  id: 'convert',
  meta: {
    en: {
      title: 'Paste a rotation',
      short: 'from any form or library, to every other',
      cite: 'beyond the article',
    },
    ru: {
      title: 'Вставьте поворот',
      tab: 'Конвертер',
      short: 'из любой формы во все остальные',
      cite: 'за пределами статьи',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.convert.alt',
  parts: () => import('./parts').then((m) => m.parts),
  scene: () => import('./scene').then((m) => m.scene),
  state: convertState,
  plays: [],
  follows: ['product', 'sense'],
});
