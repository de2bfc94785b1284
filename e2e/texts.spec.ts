import type { Page } from '@playwright/test';
import { CHAPTERS } from '../src/chapters/registry';
import { expect, gotoApp, test } from './fixtures';

const STATE = 'phi=40&n=-1,1,1&theta=60&m=1,2,3';

/**
 * The words of the chapter panel as a reader sees them: the panel's text with every typeset
 * formula and every piece of code taken out, once KaTeX has typeset them all (no formula shown
 * as its fallback text).
 */
async function panelWords(page: Page, name: string): Promise<string> {
  const panel = page.getByRole('complementary', { name });
  await expect(panel).toBeVisible();
  await expect(panel.getByTestId('formula-text')).toHaveCount(0);
  return panel.evaluate((el) => {
    const copy = el.cloneNode(true) as HTMLElement;
    for (const math of copy.querySelectorAll('.katex, [role="tooltip"], code, pre')) math.remove();
    return copy.textContent ?? '';
  });
}

test('no chapter shows a bare “vec” in its words, in either language', async ({ page }) => {
  test.slow(); // every chapter, twice
  for (const [lang, panel] of [
    ['en', 'Chapter panel'],
    ['ru', 'Панель главы'],
  ] as const) {
    for (const { id } of CHAPTERS) {
      await gotoApp(page, `?v=1&ch=${id}&lang=${lang}&${STATE}`);
      const words = await panelWords(page, panel);
      expect(words, `${lang} ${id}`).not.toMatch(/\bvec\b/);
      // Russian prose writes decimals with a comma; the numbers of readouts are not prose.
      if (lang === 'ru') {
        const prose = await page.getByRole('region', { name: 'На что смотреть' }).evaluate((el) => {
          const copy = el.cloneNode(true) as HTMLElement;
          for (const math of copy.querySelectorAll('.katex, .formula, code, pre')) math.remove();
          return copy.textContent ?? '';
        });
        expect(prose.replace(/\((?:\d+(?:\.\d+)+[–-]?)+\)/g, ''), `ru ${id}`).not.toMatch(/\d\.\d/);
      }
    }
  }
});

test('with p = −1, Left says that vec p = 0, not that it lies on the axis', async ({ page }) => {
  await gotoApp(page, `?v=1&ch=left&lang=en&${STATE}`);
  await page.getByRole('combobox', { name: 'Presets' }).selectOption('pMinusOne');
  const note = page.getByRole('note');
  await expect(note).toContainText('p = ±1, so');
  await expect(note).toContainText('qp = ±q moves along that line');
  await expect(note).not.toContainText('lies on the axis');
});

test('with q = 1, Right names no sense of turning for a turn that is not there', async ({
  page,
}) => {
  await gotoApp(page, `?v=1&ch=right&lang=en&${STATE}`);
  await expect(page.getByText(/^always −θ/)).toBeVisible();
  await page.getByRole('combobox', { name: 'Presets' }).selectOption('qOne');
  await expect(page.getByTestId('readout-turn')).toContainText('no direction to turn');
  await expect(page.getByText(/^always −θ/)).toHaveCount(0);
});

test('a glossary term shows its definition on focus and on a click, and Escape hides it', async ({
  page,
}) => {
  await gotoApp(page, `?v=1&ch=left&lang=en&${STATE}`);
  const text = page.getByRole('region', { name: 'What to look at' });
  const term = text.getByRole('button', { name: 'q-frame', exact: true }).first();
  await expect(term).toHaveAttribute('aria-expanded', 'false');
  await term.focus();
  const tip = page.getByRole('tooltip');
  await expect(tip).toBeVisible();
  await expect(tip).toContainText('the axis n of q points along +z');
  await expect(term).toHaveAccessibleDescription(/the axis n of q points along \+z/);
  await term.press('Escape');
  await expect(tip).toBeHidden();
  await term.click();
  await expect(tip).toBeVisible();
  await page.mouse.move(0, 0);
  await expect(tip).toBeVisible();
  await term.click();
  await expect(tip).toBeHidden();
});

test('the glossary reads in Russian', async ({ page }) => {
  await gotoApp(page, `?v=1&ch=algebra&lang=ru&${STATE}`);
  await page.getByRole('button', { name: 'Показать ответ' }).click();
  const term = page.getByRole('button', { name: '[u, v]', exact: true }).first();
  await term.focus();
  await expect(page.getByRole('tooltip')).toContainText('векторное произведение');
});
