import './debug-hook';
import { expect, gotoApp, test } from './fixtures';

// The `pageProblems` fixture (automatic) fails these tests on any console error, uncaught page
// error, or request to a non-localhost origin.

test('loads from a sub-path without errors and becomes ready', async ({ page, baseURL }) => {
  await gotoApp(page);
  expect(new URL(page.url()).pathname).toBe(new URL(baseURL ?? '').pathname);
  await expect(page.locator('html')).toHaveAttribute('data-ready', 'true');
});

test('has a heading and a canvas', async ({ page }) => {
  await gotoApp(page);
  await expect(page.locator('h1')).toHaveCount(1);
  await expect(page.locator('h1')).toBeVisible();
  await expect(page.locator('h1')).not.toBeEmpty();
  const canvas = page.locator('canvas').first();
  await expect(canvas).toBeVisible();
  const box = await canvas.boundingBox();
  expect(box?.width ?? 0).toBeGreaterThan(0);
  expect(box?.height ?? 0).toBeGreaterThan(0);
});

// Each shader program costs software WebGL 20–25 ms to compile before the first frame can show,
// so the scene keeps to few: one for every thick line, one per kind of surface.
test('the first chapter draws its first frame with four shader programs', async ({ page }) => {
  await gotoApp(page);
  const programs = await page.evaluate(() => window.__qgDebug?.programs() ?? []);
  expect(programs, programs.join('\n')).toHaveLength(4);
});
