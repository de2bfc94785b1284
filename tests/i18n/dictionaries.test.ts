import { describe, expect, it } from 'vitest';
import { browserLang, LANGS, type MessageKey, translate } from '../../src/i18n';
import { allMessages } from '../messages';

const dictionaries = await allMessages();

const placeholders = (text: string) => [...text.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();

describe('the dictionaries', () => {
  const [first, ...others] = LANGS.map((lang) => ({
    lang,
    keys: Object.keys(dictionaries[lang]).sort(),
  }));

  it('have exactly the same keys in every language', () => {
    for (const other of others) expect(other.keys).toEqual(first?.keys);
  });

  it('have no empty text in any language', () => {
    for (const lang of LANGS) {
      for (const [key, text] of Object.entries(dictionaries[lang])) {
        expect(text.trim(), `${lang}:${key}`).not.toBe('');
      }
    }
  });

  it('use the same placeholders for a key in every language', () => {
    for (const key of first?.keys ?? []) {
      const expected = placeholders(dictionaries.en[key as MessageKey]);
      expect(placeholders(dictionaries.ru[key as MessageKey]), key).toEqual(expected);
    }
  });

  it('differ between English and Russian for prose', () => {
    expect(dictionaries.ru['left.notice']).not.toBe(dictionaries.en['left.notice']);
    expect(dictionaries.ru['left.notice']).toMatch(/[а-яё]/i);
  });
});

describe('translate', () => {
  it('fills placeholders and leaves unknown ones visible', () => {
    expect(translate('en', 'control.play', { name: 'φ' })).toBe('Play φ');
    expect(translate('ru', 'control.play', { name: 'φ' })).toBe('Запустить φ');
    expect(translate('en', 'control.play')).toBe('Play {name}');
  });
});

describe('browserLang', () => {
  it('takes the first supported language of the browser', () => {
    expect(browserLang(['ru-RU', 'en-US'])).toBe('ru');
    expect(browserLang(['de-DE', 'en-GB', 'ru'])).toBe('en');
    expect(browserLang(['de-DE', 'ru'])).toBe('ru');
  });
  it('falls back to English', () => {
    expect(browserLang([])).toBe('en');
    expect(browserLang(undefined)).toBe('en');
    expect(browserLang(['fr'])).toBe('en');
  });
});
