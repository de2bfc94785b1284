import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Unit quaternions" chapter, in English and Russian. */
export const unitTexts = defineTexts(
  {
    'chapter.unit.title': 'Unit quaternions',
    'chapter.unit.short': 'q as a point of the unit ball',
    'chapter.unit.cite': '§6, (6.1), (6.31)',
    'chapter.unit.alt': 'The figure of the chapter “Unit quaternions”.',
  },
  {
    'chapter.unit.title': 'Единичные кватернионы',
    'chapter.unit.short': 'q как точка единичного шара',
    'chapter.unit.cite': '§6, (6.1), (6.31)',
    'chapter.unit.alt': 'Рисунок главы «Единичные кватернионы».',
  },
);
