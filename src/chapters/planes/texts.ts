import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "2+2 planes" chapter, in English and Russian. */
export const planesTexts = defineTexts(
  {
    'chapter.planes.title': '2+2 planes',
    'chapter.planes.short': 'the (w,z) and (x,y) planes',
    'chapter.planes.cite': '§6, (6.7)–(6.8), (6.18)',
    'chapter.planes.alt': 'The figure of the chapter “2+2 planes”.',
  },
  {
    'chapter.planes.title': 'Плоскости 2+2',
    'chapter.planes.short': 'плоскости (w,z) и (x,y)',
    'chapter.planes.cite': '§6, (6.7)–(6.8), (6.18)',
    'chapter.planes.alt': 'Рисунок главы «Плоскости 2+2».',
  },
);
