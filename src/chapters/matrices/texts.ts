import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Matrices" chapter, in English and Russian. */
export const matricesTexts = defineTexts(
  {
    'chapter.matrices.title': 'Matrices',
    'chapter.matrices.short': 'the same product as matrices',
    'chapter.matrices.cite': 'preamble, (6.4)–(6.6)',
    'chapter.matrices.alt': 'The figure of the chapter “Matrices”.',
  },
  {
    'chapter.matrices.title': 'Матрицы',
    'chapter.matrices.short': 'то же произведение в матрицах',
    'chapter.matrices.cite': 'preamble, (6.4)–(6.6)',
    'chapter.matrices.alt': 'Рисунок главы «Матрицы».',
  },
);
