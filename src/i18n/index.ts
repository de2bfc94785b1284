/**
 * The dictionaries and the `t()` lookup. The common English texts are part of the page; the
 * Russian ones load when Russian is chosen. Chapters bring their own texts (each chapter's
 * texts.en.ts and texts.ru.ts) and add them here when the chapter loads, so this module knows
 * no chapter: a chapter's keys reach the `MessageKey` type through `ChapterMessages`.
 */
import { type CommonKey, commonEn } from './en';

/**
 * The message keys that chapters bring. Each chapter's texts.en.ts adds its keys here by
 * declaration merging, with its title, short title and citation (`ChapterMetaKeys`).
 */
// biome-ignore lint/suspicious/noEmptyInterface: filled by declaration merging
export interface ChapterMessages {}

/** A chapter's title, short title and place in the article: the registry adds them from its manifest. */
export type ChapterMetaKeys<Id extends string> =
  `chapter.${Id}.${'title' | 'tab' | 'short' | 'cite'}`;

export type MessageKey = CommonKey | (keyof ChapterMessages & string);
export type Messages = { readonly [K in MessageKey]: string };

/** A dictionary of the same keys as `en`, in another language (a missing key does not compile). */
export type Translation<E> = { readonly [K in keyof E]: string };

export type Lang = 'en' | 'ru';
export const LANGS: readonly Lang[] = ['en', 'ru'];

/** True for a supported language code. */
export function isLang(value: unknown): value is Lang {
  return value === 'en' || value === 'ru';
}

type Dictionary = Partial<Record<MessageKey, string>>;

const dictionaries: { readonly [L in Lang]: Dictionary } = { en: { ...commonEn }, ru: {} };

/** Adds texts to a language's dictionary (a chapter's, when it loads). */
export function addMessages(lang: Lang, messages: Readonly<Record<string, string>>): void {
  Object.assign(dictionaries[lang], messages);
}

/** Where the texts of one part of the page come from, in each language. */
export type TextSource = { readonly [L in Lang]: () => Promise<Readonly<Record<string, string>>> };

const COMMON: TextSource = {
  en: () => Promise.resolve(commonEn),
  ru: () => import('./ru').then((m) => m.commonRu),
};

/** The text sources in use (the common texts and those of each loaded chapter), by name. */
const sources = new Map<string, TextSource>([['common', COMMON]]);
const loads = new Map<string, Promise<void>>();

function loadSource(name: string, source: TextSource, lang: Lang): Promise<void> {
  const key = `${name}:${lang}`;
  let promise = loads.get(key);
  if (!promise) {
    promise = source[lang]().then((messages) => addMessages(lang, messages));
    // A failed load (offline before it was cached) may be tried again.
    promise.catch(() => loads.delete(key));
    loads.set(key, promise);
  }
  return promise;
}

/**
 * Loads the texts of `name` (a chapter) in `lang`, and keeps the source, so that a later
 * language switch loads them in that language too.
 */
export function loadTexts(name: string, source: TextSource, lang: Lang): Promise<void> {
  sources.set(name, source);
  return loadSource(name, source, lang);
}

/** Loads every text in use in `lang`: call it before the page switches to that language. */
export function loadLanguage(lang: Lang): Promise<void> {
  return Promise.all([...sources].map(([name, source]) => loadSource(name, source, lang))).then(
    () => {},
  );
}

/**
 * The text for `key` in `lang`, with `{name}` placeholders filled from `vars`. A text not loaded
 * in `lang` falls back to English, then to the key itself, so the page never shows nothing.
 */
export function translate(
  lang: Lang,
  key: MessageKey,
  vars?: Readonly<Record<string, string | number>>,
): string {
  const text = dictionaries[lang][key] ?? dictionaries.en[key] ?? key;
  if (!vars) return text;
  return text.replace(/\{(\w+)\}/g, (whole: string, name: string) =>
    name in vars ? String(vars[name]) : whole,
  );
}

/** The texts of `lang` loaded so far (for tests that compare the two languages). */
export function loadedMessages(lang: Lang): Readonly<Dictionary> {
  return dictionaries[lang];
}

/** The default language: the first of the browser's preferred languages that we support. */
export function browserLang(languages: readonly string[] | undefined): Lang {
  for (const tag of languages ?? []) {
    const base = tag.toLowerCase().split('-')[0];
    if (isLang(base)) return base;
  }
  return 'en';
}
