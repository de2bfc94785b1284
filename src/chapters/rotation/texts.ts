import { defineTexts } from '../../i18n/defineTexts';

/** The texts of the "Rotation q p q⁻¹" chapter, in English and Russian. */
export const rotationTexts = defineTexts(
  {
    'chapter.rotation.title': 'Rotation q p q⁻¹',
    'chapter.rotation.short': 'the cone and the double angle',
    'chapter.rotation.cite': '§6, (6.24)–(6.29)',
    'chapter.rotation.alt': 'The figure of the chapter “Rotation q p q⁻¹”.',
  },
  {
    'chapter.rotation.title': 'Поворот q p q⁻¹',
    'chapter.rotation.short': 'конус и двойной угол',
    'chapter.rotation.cite': '§6, (6.24)–(6.29)',
    'chapter.rotation.alt': 'Рисунок главы «Поворот q p q⁻¹».',
  },
);
