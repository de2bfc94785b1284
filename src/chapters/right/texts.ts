import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Right multiplication" chapter, in English and Russian. */
export const rightTexts = defineTexts(
  {
    'chapter.right.title': 'Right multiplication',
    'chapter.right.short': 'p acts on q',
    'chapter.right.cite': '§6, (6.19)–(6.23)',
    'chapter.right.alt': 'The figure of the chapter “Right multiplication”.',
  },
  {
    'chapter.right.title': 'Умножение справа',
    'chapter.right.short': 'p действует на q',
    'chapter.right.cite': '§6, (6.19)–(6.23)',
    'chapter.right.alt': 'Рисунок главы «Умножение справа».',
  },
);
