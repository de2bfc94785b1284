import type { Page } from '@playwright/test';
import { registry } from '../src/chapters/registry';
import { expect, gotoApp, test } from './fixtures';

/**
 * What is not a decimal number though it looks like one: the article's equation and section
 * numbers, "(6.18)", "(6.16)–(6.18)", "(6.4–6.5)", "§4.1.7", "4.1.7–4.1.10", which Russian writes with
 * points too.
 */
const NOT_DECIMALS = [
  /\(\d+(?:\.\d+)+(?:\s*[–-]\s*\d+(?:\.\d+)+)?\)/g,
  /§\s*\d+(?:\.\d+)*/g,
  /\d+\.\d+\.\d+(?:\.\d+)*/g,
];

/**
 * A number written with the other language's decimal separator. In English a comma between two
 * numbers with points, "(0.603,0.211)", separates a vector's components (KaTeX spaces it); a
 * decimal comma is a lone "0,603".
 */
const WRONG = { ru: /\d\.\d/, en: /(?<![\d.,])\d+,\d+(?![\d.,])/ } as const;

/**
 * Code quoted as written (a constructor call, a snippet, the converter's paste box) keeps the
 * programming language's decimal point in either language, so it is not read.
 */
const CODE = 'code, pre, [translate="no"]';

/** What a reader sees of the chapter as text: prose, readouts, formulas (KaTeX's own glyphs) and labels, and the boxes' values and placeholders; not code. */
async function shownText(page: Page): Promise<string[]> {
  const main = page.getByRole('main');
  // The text as rendered: KaTeX's TeX source (its MathML annotation) is not shown, so not read.
  // Code is hidden while the text is read, and shown again.
  const text = await main.evaluate((el, code) => {
    const hidden = [...el.querySelectorAll<HTMLElement>(code)].filter(
      (c) => c.style.display !== 'none',
    );
    for (const c of hidden) c.style.display = 'none';
    // biome-ignore lint/performance/useDomNodeTextContent: what is shown is what is checked
    const shown = (el as HTMLElement).innerText;
    for (const c of hidden) c.style.display = '';
    return shown;
  }, CODE);
  const boxes = await main
    .getByRole('textbox')
    .evaluateAll(
      (inputs, code) =>
        inputs
          .filter((input) => !input.matches(code))
          .flatMap((input) => [
            (input as HTMLInputElement).value,
            (input as HTMLInputElement).placeholder,
          ]),
      CODE,
    );
  return [...text.split('\n'), ...boxes].map((line) =>
    NOT_DECIMALS.reduce((rest, pattern) => rest.replace(pattern, '∎'), line),
  );
}

for (const lang of ['ru', 'en'] as const) {
  test.describe(`one decimal separator in ${lang}`, () => {
    for (const id of registry.ids) {
      test(`${id}: every number in prose, readouts and formulas uses the ${lang === 'ru' ? 'comma' : 'point'}`, async ({
        page,
      }) => {
        await gotoApp(page, `?v=1&ch=${id}&lang=${lang}`);
        // Formulas typeset (KaTeX loads lazily), and the text carries numbers at all.
        await expect(page.getByRole('main').getByTestId('formula-text')).toHaveCount(0);
        const lines = await shownText(page);
        const decimal = lang === 'ru' ? /\d,\d/ : /\d\.\d/;
        expect(
          lines.some((line) => decimal.test(line)),
          'no decimal number found at all',
        ).toBe(true);
        expect(lines.filter((line) => WRONG[lang].test(line))).toEqual([]);
      });
    }
  });
}
