/**
 * The texts as prose: one decimal separator per language, no raw "vec" in words, math that
 * typesets, and markup only where the page renders it as markup.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { parseProse, proseWords } from '../../src/components/prose';
import { LANGS } from '../../src/i18n';
import { allMessages } from '../messages';

const dictionaries = await allMessages();

/**
 * Texts that are not prose: a link's own syntax, where `1.2,30` is what the user must type, and
 * labels drawn in the 3D scene, which are plain strings (they cannot hold math).
 */
const LINK_SYNTAX = new Set(['url.notComplex']);
const SCENE_LABELS = new Set(['algebra.scene.uv']);

/** An equation number of the article, such as (6.18) or (4.1.7–4.1.10): not a decimal. */
const EQUATION = /\((?:\d+(?:\.\d+)+[–-]?)+\)/g;

/** Code quoted as written (`…` in prose.ts): its decimals are the language's, not the page's. */
const CODE = /`[^`]*`/g;

const entries = (lang: (typeof LANGS)[number]) => Object.entries(dictionaries[lang]);

describe('the texts as prose', () => {
  it('write decimals with a comma in Russian, in words and in math alike', () => {
    for (const [key, text] of entries('ru')) {
      if (LINK_SYNTAX.has(key)) continue;
      expect(text.replace(EQUATION, '').replace(CODE, ''), `ru:${key}`).not.toMatch(/\d\.\d/);
    }
  });

  it('write decimals with a point in English', () => {
    for (const [key, text] of entries('en')) {
      if (LINK_SYNTAX.has(key)) continue;
      expect(text.replace(CODE, ''), `en:${key}`).not.toMatch(/\d,\d/);
    }
  });

  it('never show a bare “vec” in words: it is typeset as math', () => {
    for (const lang of LANGS) {
      for (const [key, text] of entries(lang)) {
        if (SCENE_LABELS.has(key)) continue;
        expect(proseWords(text), `${lang}:${key}`).not.toMatch(/\bvec\b/);
      }
    }
  });

  it('hold no control characters (a lone backslash in TS would make one: "\\v" is a tab)', () => {
    for (const lang of LANGS) {
      for (const [key, text] of entries(lang)) {
        // biome-ignore lint/suspicious/noControlCharactersInRegex: that is what is looked for
        expect(text, `${lang}:${key}`).not.toMatch(/[\u0000-\u001f]/);
      }
    }
  });

  it('hold math that KaTeX typesets without an error', () => {
    for (const lang of LANGS) {
      for (const [key, text] of entries(lang)) {
        const pieces = parseProse(text).flatMap((p) => (p.kind === 'term' ? p.label : [p]));
        for (const piece of pieces) {
          if (piece.kind !== 'math') continue;
          expect(
            () => katex.renderToString(piece.tex, { throwOnError: true }),
            `${lang}:${key}`,
          ).not.toThrow();
        }
      }
    }
  });
});

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return /\.tsx?$/.test(name) && !/texts\.\w\w\.ts$|i18n/.test(path) ? [path] : [];
  });
}

describe('texts with markup', () => {
  const marked = Object.entries(dictionaries.en)
    .filter(([key, text]) => /\$|\[\[/.test(text) || /\$|\[\[/.test(dictionaries.ru[key as never]))
    .map(([key]) => key);
  const files = sourceFiles('src').map((path) => ({ path, code: readFileSync(path, 'utf8') }));

  it('exist, so that the next check checks something', () => {
    expect(marked.length).toBeGreaterThan(10);
  });

  it('are shown only by components that render markup (Prose, InlineProse or a glossary term)', () => {
    for (const key of marked) {
      if (key.startsWith('glossary.')) continue; // read by GlossaryTerm itself
      const users = files.filter((f) => f.code.includes(`'${key}'`));
      expect(users.length, `${key} is used somewhere`).toBeGreaterThan(0);
      for (const user of users) {
        expect(user.code, `${user.path} shows ${key}`).toMatch(/<(Inline)?Prose\b/);
      }
    }
  });
});
