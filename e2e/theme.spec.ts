import type { Locator, Page } from '@playwright/test';
import { LIGHT_PALETTES, PALETTES } from '../src/scene/palette';
import { expect, gotoApp, settle, test } from './fixtures';
import { pixelsOfColours } from './pixels';

// Themes for slides: theme=dark|light|auto, bg=transparent and scale=. The page's own default
// colour scheme in these tests is dark (playwright.config.ts); light is emulated where tested.

const STATE = 'v=1&ch=left&lang=en&phi=40&n=0,0,1&theta=65&m=1,0,0';
const LIGHT = LIGHT_PALETTES.default.background;
const DARK = PALETTES.default.background;
/** A colour no theme uses, for a host page's background. */
const HOST = '#ff00ff';

/** The share of a 24 px square at the top-left corner of `box` that is `colour`. */
async function cornerShare(page: Page, box: Locator, colour: string): Promise<number> {
  await settle(page);
  const rect = await box.boundingBox();
  if (!rect) throw new Error('not shown');
  const png = await page.screenshot({
    clip: { x: rect.x + 4, y: rect.y + 4, width: 24, height: 24 },
  });
  const [count = 0] = await pixelsOfColours(page, png, [colour], 12);
  return count / (24 * 24);
}

test('theme=light draws the page and the 3D view on white, theme=dark on the dark background', async ({
  page,
}) => {
  await gotoApp(page, `?${STATE}&theme=light`);
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'light');
  const canvas = page.locator('canvas');
  expect(await cornerShare(page, canvas, LIGHT)).toBeGreaterThan(0.95);
  expect(await page.evaluate(() => getComputedStyle(document.body).color)).toBe('rgb(11, 12, 14)');
  // The scene's materials take the light palette's colours.
  const colours = await page.evaluate(() => window.__qgDebug?.colours() ?? []);
  expect(colours).toContain(LIGHT_PALETTES.default.product);
  expect(colours).not.toContain(PALETTES.default.product);

  await gotoApp(page, `?${STATE}&theme=dark`);
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'dark');
  expect(await cornerShare(page, canvas, DARK)).toBeGreaterThan(0.95);
});

test('theme=auto follows the system’s colour scheme as it changes', async ({ page }) => {
  await gotoApp(page, `?${STATE}`);
  const html = page.locator('html');
  const canvas = page.locator('canvas');
  await expect(html).toHaveAttribute('data-theme', 'dark');
  await page.emulateMedia({ colorScheme: 'light' });
  await expect(html).toHaveAttribute('data-theme', 'light');
  await expect.poll(() => cornerShare(page, canvas, LIGHT)).toBeGreaterThan(0.95);
  await page.emulateMedia({ colorScheme: 'dark' });
  await expect(html).toHaveAttribute('data-theme', 'dark');
  await expect.poll(() => cornerShare(page, canvas, DARK)).toBeGreaterThan(0.95);
  expect(new URL(page.url()).searchParams.has('theme')).toBe(false);
});

test('the theme switch is reached by keyboard, named in both languages, and remembered', async ({
  page,
}) => {
  await gotoApp(page, `?${STATE}`);
  const button = page.getByRole('button', { name: 'Theme: Auto' });
  await button.focus();
  await page.keyboard.press('Enter');
  await expect(page.getByRole('button', { name: 'Theme: Dark' })).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(page.getByRole('button', { name: 'Theme: Light' })).toBeFocused();
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'light');
  await expect.poll(() => new URL(page.url()).searchParams.get('theme')).toBe('light');
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByRole('button', { name: 'Тема: Светлая' })).toBeVisible();

  // A new visit whose link names no theme opens in the one chosen last.
  await gotoApp(page, '?v=1&ch=left&lang=ru');
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'light');
  await expect(page.getByRole('button', { name: 'Тема: Светлая' })).toBeVisible();
});

test('a bad theme, background or scale is named in the page’s language and changes nothing', async ({
  page,
}) => {
  await gotoApp(page, `?${STATE}&theme=sepia&bg=white&scale=3`);
  const notice = page.getByRole('status').filter({ hasText: 'theme' });
  await expect(notice).toContainText('theme (no such theme: use auto, dark, light)');
  await expect(notice).toContainText('bg (the background can only be made transparent');
  await expect(notice).toContainText('scale (');
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'dark');
  expect(await page.evaluate(() => getComputedStyle(document.documentElement).fontSize)).toBe(
    '16px',
  );

  await gotoApp(page, '?v=1&ch=left&lang=ru&theme=sepia');
  await expect(page.getByRole('status').filter({ hasText: 'theme' })).toContainText(
    'такой темы нет',
  );
});

test('a transparent embed shows its host page’s background through the page and the 3D view', async ({
  page,
}) => {
  const src = `./?${STATE}&embed=1&controls=0&theme=light&bg=transparent`;
  await page.route('**/theme-host.html', (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><body style="margin:0;background:${HOST}">
        <iframe id="figure" title="figure" src="${src}" style="width:800px;height:450px;border:0"></iframe>
        </body></html>`,
    }),
  );
  await page.goto('./theme-host.html');
  const frame = page.frameLocator('#figure');
  await expect(frame.locator('html')).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  await expect(frame.locator('html')).toHaveAttribute('data-bg', 'transparent');
  expect(await cornerShare(page, page.locator('#figure'), HOST)).toBeGreaterThan(0.95);
});

test('a PNG export with bg=transparent is transparent around the figure, in the theme shown', async ({
  page,
}) => {
  await gotoApp(page, `?${STATE}&theme=light&bg=transparent`);
  await page.getByText('Share', { exact: true }).click();
  await page.getByRole('button', { name: 'Export picture…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export the figure' });
  // bg=transparent starts the export transparent too.
  await expect(dialog.getByRole('checkbox', { name: 'Transparent background' })).toBeChecked();
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Download PNG' }).click();
  const stream = await (await download).createReadStream();
  const chunks: Buffer[] = [];
  for await (const chunk of stream) chunks.push(chunk as Buffer);
  const png = Buffer.concat(chunks).toString('base64');
  const { clear, product } = await page.evaluate(
    async ([base64, red]) => {
      const image = new Image();
      image.src = `data:image/png;base64,${base64}`;
      await image.decode();
      const canvas = document.createElement('canvas');
      canvas.width = image.width;
      canvas.height = image.height;
      const context = canvas.getContext('2d');
      if (!context) throw new Error('no 2D canvas');
      context.drawImage(image, 0, 0);
      const data = context.getImageData(0, 0, image.width, image.height).data;
      const [r, g, b] = [1, 3, 5].map((at) => Number.parseInt(red.slice(at, at + 2), 16));
      let transparent = 0;
      let reds = 0;
      for (let k = 0; k < data.length; k += 4) {
        if (data[k + 3] === 0) transparent++;
        const d =
          Math.abs((data[k] ?? 0) - (r ?? 0)) +
          Math.abs((data[k + 1] ?? 0) - (g ?? 0)) +
          Math.abs((data[k + 2] ?? 0) - (b ?? 0));
        if ((data[k + 3] ?? 0) > 250 && d < 60) reds++;
      }
      return { clear: transparent / (data.length / 4), product: reds };
    },
    [png, LIGHT_PALETTES.default.product] as const,
  );
  expect(clear).toBeGreaterThan(0.5);
  expect(product).toBeGreaterThan(50);
});

test('scale=1.5 makes the text and the labels half as large again', async ({ page }) => {
  const labelHeight = async () => {
    const boxes = await page.evaluate(() => window.__qgDebug?.labelBoxes() ?? []);
    const qp = boxes.find((box) => box.text === 'qp');
    if (!qp) throw new Error('no qp label');
    return qp.height;
  };
  const titleSize = () =>
    page
      .getByRole('heading', { level: 2, name: /Left multiplication/ })
      .evaluate((el) => Number.parseFloat(getComputedStyle(el).fontSize));
  await gotoApp(page, `?${STATE}&embed=1`);
  const plain = { label: await labelHeight(), text: await titleSize() };
  await gotoApp(page, `?${STATE}&embed=1&scale=1.5`);
  expect(await labelHeight()).toBeGreaterThan(plain.label * 1.3);
  expect(await titleSize()).toBeCloseTo(plain.text * 1.5, 1);
  expect(new URL(page.url()).searchParams.get('scale')).toBe('1.5');
});
