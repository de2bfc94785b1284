import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Special frames" chapter, in English and Russian. */
export const framesTexts = defineTexts(
  {
    'chapter.frames.title': 'Special frames',
    'chapter.frames.short': 'three turns that simplify everything',
    'chapter.frames.cite': '§6, (6.9)–(6.17)',
    'chapter.frames.alt': 'The figure of the chapter “Special frames”.',
  },
  {
    'chapter.frames.title': 'Специальные системы координат',
    'chapter.frames.short': 'три поворота, которые всё упрощают',
    'chapter.frames.cite': '§6, (6.9)–(6.17)',
    'chapter.frames.alt': 'Рисунок главы «Специальные системы координат».',
  },
);
