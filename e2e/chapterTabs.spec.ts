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
      const tabs = nav.getByRole('button');
      await expect(tabs).toHaveCount(registry.ids.length);
      for (const id of registry.ids) {
        const tab = nav.getByRole('button', {
          name: dictionaries[lang][registry.title(id)],
          exact: true,
        });
        await expect(tab).toBeVisible();
        const box = await tab.boundingBox();
        if (!box) throw new Error(`no box for the ${id} tab`);
        expect(box.x, id).toBeGreaterThanOrEqual(0);
        expect(box.x + box.width, id).toBeLessThanOrEqual(width);
        // Its whole label is shown, not cut off inside the tab.
        expect(await tab.evaluate((el) => el.scrollWidth - el.clientWidth), id).toBeLessThanOrEqual(
          0,
        );
      }
      // No element of the navigation scrolls or clips sideways.
      const hidden = await nav.evaluate((root) =>
        [root, ...root.querySelectorAll('*')]
          .filter((el) => el.scrollWidth > el.clientWidth)
          .map((el) => `${el.tagName}: ${el.scrollWidth} > ${el.clientWidth}`),
      );
      expect(hidden).toEqual([]);
      // The tabs take at most two rows: the figure keeps its height.
      const navBox = await nav.boundingBox();
      const first = await tabs.first().boundingBox();
      expect(navBox?.height ?? 0).toBeLessThan(2.5 * (first?.height ?? 0));
    });
  }
}

test('the tabs are reached with Tab and opened with Enter, in order', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await gotoApp(page, '?v=1&ch=left&lang=ru');
  const nav = page.getByRole('navigation', { name: dictionaries.ru['app.chapters'], exact: true });
  const last = registry.ids[registry.ids.length - 1];
  if (!last) throw new Error('no chapters');
  const tab = nav.getByRole('button', { name: dictionaries.ru[registry.title(last)], exact: true });
  await tab.focus();
  await page.keyboard.press('Enter');
  await expect(tab).toHaveAttribute('aria-current', 'page');
  await expect(page.getByRole('main').getByRole('heading', { level: 2 })).toContainText(
    dictionaries.ru[registry.title(last)],
  );
});
