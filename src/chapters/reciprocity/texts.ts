import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Reciprocity" chapter, in English and Russian. */
export const reciprocityTexts = defineTexts(
  {
    'chapter.reciprocity.title': 'Reciprocity',
    'chapter.reciprocity.short': 'one product, two cylinders',
    'chapter.reciprocity.cite': '§6, (6.19)–(6.23)',
    'chapter.reciprocity.alt': 'The figure of the chapter “Reciprocity”.',
  },
  {
    'chapter.reciprocity.title': 'Взаимность',
    'chapter.reciprocity.short': 'одно произведение, два цилиндра',
    'chapter.reciprocity.cite': '§6, (6.19)–(6.23)',
    'chapter.reciprocity.alt': 'Рисунок главы «Взаимность».',
  },
);
