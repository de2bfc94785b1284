import { registry } from '../src/chapters/registry';
import type { Lang } from '../src/i18n';
import { allMessages } from '../tests/messages';
import { chapterTitle, expect, gotoApp, test } from './fixtures';

const CHAPTER_IDS = registry.ids;

const dictionaries = await allMessages();

const { en, ru } = dictionaries;

/**
 * Every text a person can read or hear on the page: text nodes and the names, titles, alternatives
 * and placeholders of elements, except inside formulas, inside an element marked as another
 * language (the language buttons name themselves) and in the figure's SVG numbers.
 */
async function readableTexts(page: import('@playwright/test').Page, lang: Lang) {
  return page.evaluate((lang) => {
    const out: string[] = [];
    const skip = (el: Element | null) =>
      !!el?.closest('.katex, .formula-text, script, style') ||
      (el?.closest('[lang]')?.getAttribute('lang') ?? lang) !== lang;
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const text = node.textContent?.trim();
      if (text && !skip(node.parentElement)) out.push(text);
    }
    for (const el of document.querySelectorAll('[aria-label], [title], [alt], [placeholder]')) {
      if (skip(el)) continue;
      for (const name of ['aria-label', 'title', 'alt', 'placeholder']) {
        const value = el.getAttribute(name)?.trim();
        if (value) out.push(value);
      }
    }
    out.push(document.title);
    return out;
  }, lang);
}

/** Whole texts of `from` that `to` says differently: none of them may be shown in `to`. */
function foreignTexts(from: typeof en, to: typeof en): Set<string> {
  const texts = new Set<string>();
  for (const key of Object.keys(from) as (keyof typeof en)[]) {
    const text = from[key];
    // Placeholders are filled in on screen, and short symbols (“φ”, “OK”) are the same in both.
    if (text !== to[key] && !text.includes('{') && text.length >= 4) texts.add(text);
  }
  return texts;
}

test.describe('the default follows the browser’s language', () => {
  test.use({ locale: 'ru-RU' });
  test('a Russian browser opens the explorer in Russian, and the choice is kept on the next visit', async ({
    page,
  }) => {
    await gotoApp(page, '?v=1&ch=left');
    await expect(page.locator('html')).toHaveAttribute('lang', 'ru');
    await expect(chapterTitle(page)).toContainText(ru['chapter.left.title']);
    await expect(page).toHaveTitle(`${ru['chapter.left.title']} — ${ru['app.title']}`);
    await page.getByRole('button', { name: 'English' }).click();
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(page).toHaveTitle(`${en['chapter.left.title']} — ${en['app.title']}`);
    // A later visit, from a link that names no language, keeps the reader's choice.
    await gotoApp(page, '?v=1&ch=complex');
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(chapterTitle(page)).toContainText(en['chapter.complex.title']);
    // A link that names one wins over the remembered choice, but only for that link: it is the
    // sender's language, and the reader's own choice is kept for the next visit.
    await gotoApp(page, '?v=1&ch=complex&lang=ru');
    await expect(chapterTitle(page)).toContainText(ru['chapter.complex.title']);
    await gotoApp(page, '?v=1&ch=complex');
    await expect(chapterTitle(page)).toContainText(en['chapter.complex.title']);
  });
});

test.describe('an English browser', () => {
  test.use({ locale: 'en-GB' });
  test('opens in English; an unknown language in the link is named and ignored', async ({
    page,
  }) => {
    await gotoApp(page, '?v=1&ch=left&lang=xx');
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(
      page.getByRole('status').filter({ hasText: 'Ignored from the link' }),
    ).toContainText('lang');
    // L switches the language from the keyboard.
    await page.locator('body').press('l');
    await expect(page.locator('html')).toHaveAttribute('lang', 'ru');
  });
});

for (const [lang, other] of [
  ['ru', 'en'],
  ['en', 'ru'],
] as const) {
  for (const chapter of CHAPTER_IDS) {
    test(`${chapter} shows no text of the other language (${lang})`, async ({ page }) => {
      const foreign = foreignTexts(dictionaries[other], dictionaries[lang]);
      await gotoApp(page, `?v=1&ch=${chapter}&lang=${lang}`);
      const explanation = page.getByRole('region', { name: dictionaries[lang]['app.explanation'] });
      await expect(explanation).not.toBeEmpty();
      // Open every reveal of the explanation, so that the answers are read too. A reveal goes
      // away once clicked, which shifts the later ones, so each is held by its element. The
      // glossary's definitions need no click: they are in the page, hidden, and read below.
      const reveals = explanation.locator('button:not(.term-trigger)');
      for (const reveal of await reveals.elementHandles()) {
        if (await reveal.evaluate((el) => el.isConnected)) await reveal.click();
      }
      const revealLabel = (dictionaries[lang] as Record<string, string>)[`${chapter}.reveal`];
      if (revealLabel) await expect(reveals.filter({ hasText: revealLabel })).toHaveCount(0);
      const shown = await readableTexts(page, lang);
      const wrong = shown.filter((text) => foreign.has(text));
      expect(wrong, `${chapter} in ${lang}`).toEqual([]);
      if (lang === 'en') {
        const cyrillic = shown.filter((text) => /[а-яё]/i.test(text));
        expect(cyrillic, `${chapter} in English`).toEqual([]);
      }
    });
  }
}
