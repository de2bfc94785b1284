/** The typed dictionaries and the `t()` lookup. */

import { algebraTexts } from '../chapters/algebra/texts';
import { complexTexts } from '../chapters/complex/texts';
import { exampleTexts } from '../chapters/example/texts';
import { framesTexts } from '../chapters/frames/texts';
import { leftTexts } from '../chapters/left/texts';
import { matricesTexts } from '../chapters/matrices/texts';
import { planesTexts } from '../chapters/planes/texts';
import { reciprocityTexts } from '../chapters/reciprocity/texts';
import { rightTexts } from '../chapters/right/texts';
import { rotationTexts } from '../chapters/rotation/texts';
import { unitTexts } from '../chapters/unit/texts';
import { commonEn } from './en';
import { commonRu } from './ru';

/** The English dictionary: the common texts and every chapter's. Its keys are the message keys. */
const en = {
  ...commonEn,
  ...complexTexts.en,
  ...algebraTexts.en,
  ...leftTexts.en,
  ...rightTexts.en,
  ...reciprocityTexts.en,
  ...framesTexts.en,
  ...planesTexts.en,
  ...rotationTexts.en,
  ...unitTexts.en,
  ...matricesTexts.en,
  ...exampleTexts.en,
};
export type MessageKey = keyof typeof en;
export type Messages = { readonly [K in MessageKey]: string };
const ru: Messages = {
  ...commonRu,
  ...complexTexts.ru,
  ...algebraTexts.ru,
  ...leftTexts.ru,
  ...rightTexts.ru,
  ...reciprocityTexts.ru,
  ...framesTexts.ru,
  ...planesTexts.ru,
  ...rotationTexts.ru,
  ...unitTexts.ru,
  ...matricesTexts.ru,
  ...exampleTexts.ru,
};
export type Lang = 'en' | 'ru';
export const LANGS: readonly Lang[] = ['en', 'ru'];

export const dictionaries: { readonly [L in Lang]: Messages } = { en, ru };

/** True for a supported language code. */
export function isLang(value: unknown): value is Lang {
  return value === 'en' || value === 'ru';
}

/** The text for `key` in `lang`, with `{name}` placeholders filled from `vars`. */
export function translate(
  lang: Lang,
  key: MessageKey,
  vars?: Readonly<Record<string, string | number>>,
): string {
  const text = dictionaries[lang][key];
  if (!vars) return text;
  return text.replace(/\{(\w+)\}/g, (whole, name: string) =>
    name in vars ? String(vars[name]) : whole,
  );
}

/** The default language: the first of the browser's preferred languages that we support. */
export function browserLang(languages: readonly string[] | undefined): Lang {
  for (const tag of languages ?? []) {
    const base = tag.toLowerCase().split('-')[0];
    if (isLang(base)) return base;
  }
  return 'en';
}
