import type { Page } from '@playwright/test';
import { latexMath } from '../src/components/latexText';
import { hasPdflatex, pdflatexError, strictProblems } from '../tests/components/latexCheck';
import { expect, gotoApp, test } from './fixtures';

/** The display formulas' TeX as KaTeX typeset it, and their numbers, once all are typeset. */
async function shownFormulas(page: Page): Promise<{ tex: string; cite: string | null }[]> {
  const formulas = page.getByTestId('display-formula');
  await expect(formulas.first()).toBeVisible();
  await expect
    .poll(async () =>
      formulas.evaluateAll((all) => all.every((f) => f.querySelector('annotation') !== null)),
    )
    .toBe(true);
  return formulas.evaluateAll((all) =>
    all.map((f) => ({
      tex: (f.querySelector('annotation')?.textContent ?? '').replace(/^\\displaystyle /, ''),
      cite: f.querySelector('.eq-number')?.textContent?.replace(/^\((.*)\)$/, '$1') ?? null,
    })),
  );
}

/** The text of the file the Share menu's `button` downloads. */
async function downloaded(page: Page, button: string): Promise<{ name: string; text: string }> {
  const target = page.getByRole('button', { name: button });
  // The menu stays open after a download; a click on its summary would close it.
  if (!(await target.isVisible())) await page.getByText(/^(Share|Поделиться)$/).click();
  const download = page.waitForEvent('download');
  await target.click();
  const file = await download;
  const chunks: Buffer[] = [];
  for await (const chunk of await file.createReadStream()) chunks.push(chunk as Buffer);
  return { name: file.suggestedFilename(), text: Buffer.concat(chunks).toString('utf8') };
}

const CASES = [
  { query: 'ch=left&frame=q', lang: 'en', title: 'Left multiplication', frame: 'q-frame' },
  { query: 'ch=matrices', lang: 'ru', title: 'Матрицы', frame: null },
  { query: 'ch=example', lang: 'en', title: 'Worked example', frame: null },
  { query: 'ch=example', lang: 'ru', title: 'Практический пример', frame: null },
] as const;

const pdflatex = hasPdflatex();

for (const c of CASES) {
  test(`the ${c.query} page (${c.lang}) exports as an article and as beamer that compile`, async ({
    page,
  }) => {
    // pdfLaTeX makes the metrics of the Cyrillic fonts the first time they are used.
    test.setTimeout(240_000);
    await gotoApp(page, `?v=1&${c.query}&lang=${c.lang}`);
    const shown = await shownFormulas(page);
    const ru = c.lang === 'ru';
    for (const [shape, button] of [
      ['article', ru ? 'Скачать .tex (article)' : 'Download .tex (article)'],
      ['beamer', ru ? 'Скачать .tex (beamer)' : 'Download .tex (beamer)'],
    ] as const) {
      const { name, text } = await downloaded(page, button);
      expect(name).toMatch(new RegExp(`^quaternion-\\w+-${shape}\\.tex$`));
      expect(text).toMatch(new RegExp(`^\\\\documentclass(\\[\\w+\\])?\\{${shape}\\}`));
      expect(text).toContain(c.title);
      if (c.frame) expect(text).toContain(`with the figure in the ${c.frame}.`);
      // Every display formula of the page, with its number, as the page shows it.
      for (const formula of shown) {
        expect(text).toContain(latexMath(formula.tex, ru).trim());
        if (formula.cite) expect(text).toContain(`\\tag{${formula.cite.replace('–', '--')}}`);
      }
      if (ru) expect(text).toMatch(/\d\{,\}\d/);
      expect(strictProblems(text)).toEqual([]);
      if (pdflatex) expect(pdflatexError(text, shape)).toBeNull();
      else {
        test.info().annotations.push({
          type: 'skip',
          description: `pdflatex is not installed here: ${shape} parsed, not compiled (CI requires it)`,
        });
      }
    }
  });
}

test('the export follows the state: φ moved, the numbers move with it', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left&lang=en');
  const before = (await downloaded(page, 'Download .tex (article)')).text;
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('45');
  const after = (await downloaded(page, 'Download .tex (article)')).text;
  expect(after).not.toBe(before);
  // A sentence's glossary term gives its words, not its hidden definition.
  expect(after).toContain('In the q-frame');
  expect(after).not.toContain('coordinates in which');
  expect(after).toContain('45.0^\\circ');
});

test('Copy LaTeX copies the body, which needs no document around it', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await gotoApp(page, '?v=1&ch=left&lang=en');
  await shownFormulas(page);
  await page.getByText('Share', { exact: true }).click();
  await page.getByRole('button', { name: 'Copy LaTeX' }).click();
  await expect(page.getByRole('status').filter({ hasText: 'LaTeX copied' })).toBeVisible();
  const body = await page.evaluate(() => navigator.clipboard.readText());
  expect(body).toContain('\\tag{6.18}');
  expect(body).not.toContain('\\documentclass');
  expect(strictProblems(body)).toEqual([]);
});
