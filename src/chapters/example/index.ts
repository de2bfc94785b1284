import { defineChapter } from '../manifest';
import { exampleState } from './state';

/** Worked example (§7): the article's rotation step by step, and the half-angle note. */
export default defineChapter({
  id: 'example',
  meta: {
    en: { title: 'Worked example', short: 'the article’s rotation, step by step', cite: '§7' },
    ru: {
      title: 'Практический пример',
      tab: 'Пример из статьи',
      short: 'поворот из статьи по шагам',
      cite: '§7',
    },
  },
  texts: {
    en: () => import('./texts.en').then((m) => m.texts),
    ru: () => import('./texts.ru').then((m) => m.texts),
  },
  sceneAlt: 'chapter.example.alt',
  parts: () => import('./parts').then((m) => m.parts),
  plays: [], // no angle control: φ or θ playing elsewhere pauses here
  state: exampleState,
  endsPath: true,
});
