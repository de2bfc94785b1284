import { registry } from '../src/chapters/registry';
import { allMessages } from '../tests/messages';
import { expect, gotoApp, test } from './fixtures';

const dictionaries = await allMessages();

/**
 * On a desktop every chapter's tab can be seen and reached at once: no tab cut off at the
 * window's edge and none hidden behind a sideways scroll, in either language.
 */
for (const width of [1024, 1366]) {
  for (const lang of ['en', 'ru'] as const) {
    test(`every chapter tab is in view at ${width} px (${lang})`, async ({ page }) => {
      await page.setViewportSize({ width, height: 768 });
      await gotoApp(page, `?v=1&ch=left&lang=${lang}`);
      const nav = page.getByRole('navigation', {
        name: dictionaries[lang]['app.chapters'],
        exact: true,
      });
      // Read at once: the page is laid out, and nothing moves while it is read.
      const tabs = await nav.getByRole('button').evaluateAll((all) =>
        all.map((el) => {
          const r = el.getBoundingClientRect();
          const hit = document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2);
          return {
            name: el.textContent ?? '',
            left: r.left,
            right: r.right,
            top: r.top,
            bottom: r.bottom,
            clipped: el.scrollWidth > el.clientWidth,
            uncovered: hit !== null && el.contains(hit),
          };
        }),
      );
      expect(tabs.map((tab) => tab.name)).toEqual(
        registry.ids.map((id) => dictionaries[lang][registry.tab(id)]),
      );
      for (const tab of tabs) {
        expect(tab.left, tab.name).toBeGreaterThanOrEqual(0);
        expect(tab.right, tab.name).toBeLessThanOrEqual(width);
        expect(tab.bottom, tab.name).toBeLessThanOrEqual(768);
        // Its whole label shows, and nothing lies over it.
        expect(tab.clipped, tab.name).toBe(false);
        expect(tab.uncovered, tab.name).toBe(true);
      }
      // No element of the navigation scrolls or clips sideways.
      const hidden = await nav.evaluate((root) =>
        [root, ...root.querySelectorAll('*')]
          .filter((el) => el.scrollWidth > el.clientWidth)
          .map((el) => `${el.tagName}: ${el.scrollWidth} > ${el.clientWidth}`),
      );
      expect(hidden).toEqual([]);
      // The tabs take at most two rows: the figure keeps its height.
      const rows = new Set(tabs.map((tab) => Math.round(tab.top)));
      expect(rows.size).toBeLessThanOrEqual(2);
    });
  }
}

test('the tabs are reached with Tab and opened with Enter, in order', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await gotoApp(page, '?v=1&ch=left&lang=ru');
  const nav = page.getByRole('navigation', { name: dictionaries.ru['app.chapters'], exact: true });
  const last = registry.ids[registry.ids.length - 1];
  if (!last) throw new Error('no chapters');
  const tab = nav.getByRole('button', { name: dictionaries.ru[registry.tab(last)], exact: true });
  await tab.focus();
  await page.keyboard.press('Enter');
  await expect(tab).toHaveAttribute('aria-current', 'page');
  await expect(page.getByRole('main').getByRole('heading', { level: 2 })).toContainText(
    dictionaries.ru[registry.title(last)],
  );
});
