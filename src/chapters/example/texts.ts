import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Worked example" chapter, in English and Russian. */
export const exampleTexts = defineTexts(
  {
    'chapter.example.title': 'Worked example',
    'chapter.example.short': 'the article’s rotation, step by step',
    'chapter.example.cite': '§7',
    'chapter.example.alt': 'The figure of the chapter “Worked example”.',
  },
  {
    'chapter.example.title': 'Практический пример',
    'chapter.example.short': 'поворот из статьи по шагам',
    'chapter.example.cite': '§7',
    'chapter.example.alt': 'Рисунок главы «Практический пример».',
  },
);
