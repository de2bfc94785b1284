import { readFile } from 'node:fs/promises';
import { pathToFileURL } from 'node:url';
import type { Download, Page } from '@playwright/test';
import { PALETTES } from '../src/scene/palette';
import { chapterNav, expect, gotoApp, test } from './fixtures';
import { pixelsOfColours } from './pixels';

const PALETTE = PALETTES.default;
const STATE = 'v=1&ch=left&lang=en&phi=40&n=0,0,1&theta=90&m=1,0,0';

/** Opens the export dialog from the Share menu. */
async function openExport(page: Page) {
  await page.getByText('Share', { exact: true }).click();
  await page.getByRole('button', { name: 'Export picture…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export the figure' });
  await expect(dialog).toBeVisible();
  return dialog;
}

async function bytesOf(download: Download): Promise<Buffer> {
  const stream = await download.createReadStream();
  const chunks: Buffer[] = [];
  for await (const chunk of stream) chunks.push(chunk as Buffer);
  return Buffer.concat(chunks);
}

/** The file a click on `button` downloads, with its suggested name. */
async function downloaded(page: Page, click: () => Promise<void>) {
  const download = page.waitForEvent('download');
  await click();
  const file = await download;
  return { name: file.suggestedFilename(), bytes: await bytesOf(file), file };
}

/** A PNG's width and height, from its IHDR chunk. */
function pngSize(png: Buffer): { width: number; height: number } {
  expect(png.subarray(1, 4).toString()).toBe('PNG');
  return { width: png.readUInt32BE(16), height: png.readUInt32BE(20) };
}

/** The RGBA of a PNG's pixel (x, y), decoded in the page. */
async function pixelAt(page: Page, png: Buffer, x: number, y: number): Promise<number[]> {
  return page.evaluate(
    async ([base64, px, py]) => {
      const image = new Image();
      image.src = `data:image/png;base64,${base64}`;
      await image.decode();
      const canvas = document.createElement('canvas');
      canvas.width = image.width;
      canvas.height = image.height;
      const context = canvas.getContext('2d');
      if (!context) throw new Error('no 2D canvas');
      context.drawImage(image, 0, 0);
      return [...context.getImageData(px, py, 1, 1).data];
    },
    [png.toString('base64'), x, y] as const,
  );
}

test('the 3D view exports at exactly 1920 × 1080, its labels and colours drawn', async ({
  page,
}) => {
  await gotoApp(page, `?${STATE}`);
  const dialog = await openExport(page);
  await expect(dialog.getByRole('combobox', { name: 'Size' })).toHaveValue('1920x1080');
  const png = await downloaded(page, () =>
    dialog.getByRole('button', { name: 'Download PNG' }).click(),
  );
  expect(png.name).toBe('quaternion-left-1920x1080.png');
  expect(pngSize(png.bytes)).toEqual({ width: 1920, height: 1080 });
  const [q = 0] = await pixelsOfColours(page, png.bytes, [PALETTE.q], 60);
  expect(q, 'pixels of q’s colour').toBeGreaterThan(200);
  // The canvas on screen is back at its own size.
  const canvas = page.locator('canvas');
  const box = await canvas.boundingBox();
  const width = await canvas.evaluate((c: HTMLCanvasElement) => c.width / devicePixelRatio);
  expect(Math.abs(width - (box?.width ?? 0))).toBeLessThan(2);
});

test('“Twice as shown” is twice the canvas, and the 1280 × 720 slide is exact', async ({
  page,
}) => {
  await gotoApp(page, `?${STATE}`);
  const dialog = await openExport(page);
  const size = dialog.getByRole('combobox', { name: 'Size' });
  await size.selectOption('double');
  const box = await page.locator('canvas').boundingBox();
  const double = await downloaded(page, () =>
    dialog.getByRole('button', { name: 'Download PNG' }).click(),
  );
  const expected = {
    width: Math.round((box?.width ?? 0) * 2),
    height: Math.round((box?.height ?? 0) * 2),
  };
  expect(pngSize(double.bytes)).toEqual(expected);
  expect(double.name).toBe(`quaternion-left-${expected.width}x${expected.height}.png`);
  await size.selectOption('1280x720');
  const slide = await downloaded(page, () =>
    dialog.getByRole('button', { name: 'Download PNG' }).click(),
  );
  expect(pngSize(slide.bytes)).toEqual({ width: 1280, height: 720 });
});

test('a transparent PNG has alpha 0 where the background was; an opaque one 255', async ({
  page,
}) => {
  await gotoApp(page, `?${STATE}`);
  const dialog = await openExport(page);
  const button = dialog.getByRole('button', { name: 'Download PNG' });
  const opaque = await downloaded(page, () => button.click());
  expect((await pixelAt(page, opaque.bytes, 2, 2))[3]).toBe(255);
  await dialog.getByRole('checkbox', { name: 'Transparent background' }).check();
  const clear = await downloaded(page, () => button.click());
  expect(clear.name).toBe('quaternion-left-transparent-1920x1080.png');
  expect((await pixelAt(page, clear.bytes, 2, 2))[3]).toBe(0);
  // The figure itself is still drawn, opaque.
  const [q = 0] = await pixelsOfColours(page, clear.bytes, [PALETTE.q], 60);
  expect(q).toBeGreaterThan(200);
});

test('a 2D figure exports as a PNG of the chosen size and as a standalone SVG', async ({
  page,
  browser,
}, testInfo) => {
  await gotoApp(page, '?v=1&ch=left&lang=en');
  await chapterNav(page).getByRole('button', { name: 'Complex numbers' }).click();
  await expect(page.getByTestId('complex-figure')).toBeVisible();
  const dialog = await openExport(page);
  await dialog.getByRole('combobox', { name: 'Size' }).selectOption('1280x720');
  const png = await downloaded(page, () =>
    dialog.getByRole('button', { name: 'Download PNG' }).click(),
  );
  expect(png.name).toBe('quaternion-complex-1280x720.png');
  expect(pngSize(png.bytes)).toEqual({ width: 1280, height: 720 });
  const [z1 = 0, z2 = 0] = await pixelsOfColours(page, png.bytes, [PALETTE.q, PALETTE.p], 60);
  expect(z1, 'pixels of z₁’s colour').toBeGreaterThan(30);
  expect(z2, 'pixels of z₂’s colour').toBeGreaterThan(30);

  const svg = await downloaded(page, () =>
    dialog.getByRole('button', { name: 'Download SVG' }).click(),
  );
  expect(svg.name).toBe('quaternion-complex.svg');
  const text = svg.bytes.toString('utf8');
  expect(text).not.toContain('var(');
  const path = testInfo.outputPath('figure.svg');
  await svg.file.saveAs(path);
  // Opened on its own, in a fresh page with none of the app's styles, it keeps its colours.
  const fresh = await browser.newPage();
  await fresh.goto(pathToFileURL(path).href);
  const colours = await fresh.evaluate(() =>
    [...document.querySelectorAll('*')].flatMap((el) => {
      const style = getComputedStyle(el);
      return [style.fill, style.stroke];
    }),
  );
  const rgb = (hex: string) =>
    `rgb(${[1, 3, 5].map((at) => Number.parseInt(hex.slice(at, at + 2), 16)).join(', ')})`;
  expect(colours).toContain(rgb(PALETTE.q));
  expect(colours).toContain(rgb(PALETTE.p));
  await fresh.screenshot({ path: testInfo.outputPath('figure-svg.png') });
  await fresh.close();
});

test('the planes beside the 3D view go to SVG, standalone, with their colours', async ({
  page,
  browser,
}, testInfo) => {
  await gotoApp(page, '?v=1&ch=planes&lang=en');
  const dialog = await openExport(page);
  const svg = await downloaded(page, () =>
    dialog.getByRole('button', { name: 'Download SVG' }).click(),
  );
  expect(svg.name).toBe('quaternion-planes.svg');
  expect(svg.bytes.toString('utf8')).not.toContain('var(');
  const path = testInfo.outputPath('planes.svg');
  await svg.file.saveAs(path);
  const fresh = await browser.newPage();
  await fresh.goto(pathToFileURL(path).href);
  // As many panels as the page shows, and the panels' text in a generic family.
  const panels = await page.locator('main .figure-slot svg:not(svg svg)').count();
  expect(await fresh.locator('svg > svg').count()).toBe(panels);
  const families = await fresh.evaluate(() =>
    [...document.querySelectorAll('text')].map((el) => getComputedStyle(el).fontFamily),
  );
  expect(families.length).toBeGreaterThan(0);
  for (const family of families) expect(['sans-serif', 'serif', 'monospace']).toContain(family);
  await fresh.screenshot({ path: testInfo.outputPath('planes-svg.png') });
  await fresh.close();
});

test('the export dialog of a text-only chapter says why there is no picture', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left&lang=en');
  await chapterNav(page).getByRole('button', { name: 'Worked example' }).click();
  await expect(page.getByRole('heading', { level: 2 })).toContainText('Worked example');
  const dialog = await openExport(page);
  await expect(dialog).toContainText('text and formulas');
  await expect(dialog.getByRole('button', { name: 'Download PNG' })).toHaveCount(0);
});

test('the one-file copy opens from disk on the state it was saved in, with no network', async ({
  page,
  browser,
}, testInfo) => {
  // It opens a 2 MB page twice in a browser of its own, in software WebGL.
  test.slow();
  await gotoApp(page, `?${STATE.replace('lang=en', 'lang=ru')}`);
  await page.getByText('Поделиться', { exact: true }).click();
  const single = await downloaded(page, () =>
    page.getByRole('button', { name: 'Скачать одним файлом' }).click(),
  );
  expect(single.name).toBe('quaternion-left.html');
  const path = testInfo.outputPath(single.name);
  await single.file.saveAs(path);
  expect((await readFile(path, 'utf8')).length).toBeGreaterThan(100_000);

  const context = await browser.newContext();
  const requests: string[] = [];
  const problems: string[] = [];
  await context.route(
    (url) => url.protocol !== 'file:',
    (route) => {
      requests.push(route.request().url());
      return route.abort('blockedbyclient');
    },
  );
  const offline = await context.newPage();
  offline.on('pageerror', (error) => problems.push(error.message));
  offline.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(msg.text());
  });
  await offline.goto(pathToFileURL(path).href);
  await offline.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(offline.getByRole('heading', { level: 2 })).toContainText('Умножение слева');
  await expect(offline.getByRole('slider', { name: /φ/ }).first()).toHaveValue('40');
  // The scene is drawn: the canvas shows q's colour.
  const shot = await offline.locator('canvas').screenshot();
  const [q = 0] = await pixelsOfColours(offline, shot, [PALETTE.q], 60);
  expect(q, 'pixels of q’s colour in the scene').toBeGreaterThan(100);
  // Another chapter, loaded lazily on the site, is inlined here too.
  await offline
    .getByRole('navigation', { name: 'Главы', exact: true })
    .getByRole('button', { name: 'Комплексные числа' })
    .click();
  await expect(offline.getByTestId('complex-figure')).toBeVisible();
  // A query of its own goes over the saved state: here an embed of it, at another angle.
  await offline.goto(`${pathToFileURL(path).href}?embed=1&phi=-60`);
  await offline.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(offline).toHaveURL(/[?&]ch=left(&|$)/);
  await expect(offline).toHaveURL(/[?&]embed=1(&|$)/);
  await expect(offline.getByRole('slider', { name: /φ/ }).first()).toHaveValue('-60');
  expect(requests).toEqual([]);
  expect(problems).toEqual([]);
  await context.close();
});
