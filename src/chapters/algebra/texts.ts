import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Algebra" chapter, in English and Russian. */
export const algebraTexts = defineTexts(
  {
    'chapter.algebra.title': 'Algebra',
    'chapter.algebra.short': 'i, j, k and the product formula',
    'chapter.algebra.cite': '§4–5, (4.1)–(5.11)',
    'chapter.algebra.alt': 'The figure of the chapter “Algebra”.',
  },
  {
    'chapter.algebra.title': 'Алгебра',
    'chapter.algebra.short': 'i, j, k и формула произведения',
    'chapter.algebra.cite': '§4–5, (4.1)–(5.11)',
    'chapter.algebra.alt': 'Рисунок главы «Алгебра».',
  },
);
