import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Complex numbers" chapter, in English and Russian. */
export const complexTexts = defineTexts(
  {
    'chapter.complex.title': 'Complex numbers',
    'chapter.complex.short': 'multiply two points of the plane',
    'chapter.complex.cite': '§2',
    'chapter.complex.alt': 'The figure of the chapter “Complex numbers”.',
  },
  {
    'chapter.complex.title': 'Комплексные числа',
    'chapter.complex.short': 'умножение точек плоскости',
    'chapter.complex.cite': '§2',
    'chapter.complex.alt': 'Рисунок главы «Комплексные числа».',
  },
);
