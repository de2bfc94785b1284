import AxeBuilder from '@axe-core/playwright';
import { registry } from '../src/chapters/registry';

const CHAPTER_IDS = registry.ids;

import { expect, gotoApp, test } from './fixtures';

for (const lang of ['en', 'ru'] as const) {
  for (const chapter of CHAPTER_IDS) {
    test(`axe finds no serious or critical violation in ${chapter} (${lang})`, async ({ page }) => {
      await gotoApp(page, `?v=1&ch=${chapter}&lang=${lang}`);
      const results = await new AxeBuilder({ page })
        .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'])
        .analyze();
      const serious = results.violations.filter(
        (v) => v.impact === 'serious' || v.impact === 'critical',
      );
      const summary = serious.map(
        (v) =>
          `${v.id} (${v.impact}): ${v.help} — ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`,
      );
      expect(summary).toEqual([]);
    });
  }
}

// The light theme (for white slides): a 3D chapter, the 2D complex plane, and the matrices' tables.
for (const lang of ['en', 'ru'] as const) {
  for (const chapter of ['left', 'complex', 'matrices'] as const) {
    test(`axe finds no serious or critical violation in ${chapter} in the light theme (${lang})`, async ({
      page,
    }) => {
      await gotoApp(page, `?v=1&ch=${chapter}&lang=${lang}&theme=light`);
      await expect(page.locator('html')).toHaveAttribute('data-theme', 'light');
      const results = await new AxeBuilder({ page })
        .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'])
        .analyze();
      const serious = results.violations.filter(
        (v) => v.impact === 'serious' || v.impact === 'critical',
      );
      const summary = serious.map(
        (v) =>
          `${v.id} (${v.impact}): ${v.help} — ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`,
      );
      expect(summary).toEqual([]);
    });
  }
}

test('the canvas has a text alternative in both languages', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left&lang=en');
  await expect(page.getByRole('img', { name: /q \(green\), p \(blue\)/ })).toBeVisible();
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByRole('img', { name: /q \(зелёная\), p \(синяя\)/ })).toBeVisible();
});

test('focus is always visible', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left');
  for (let i = 0; i < 6; i++) {
    await page.keyboard.press('Tab');
    const outline = await page.evaluate(() => {
      const el = document.activeElement;
      return el && el !== document.body ? getComputedStyle(el).outlineStyle : 'none';
    });
    expect(outline).not.toBe('none');
  }
});
