import type { Page } from '@playwright/test';
import { PALETTES } from '../src/scene/palette';
import { expectDebugHook } from './debug-hook';
import { chapterNav, chapterTitle, expect, gotoApp, settle, test } from './fixtures';

const { default: STANDARD, cb: SAFE } = PALETTES;

/** The colours of the scene's materials now, as '#rrggbb' (the debug hook reads them). */
async function sceneColours(page: Page): Promise<string[]> {
  await settle(page);
  return page.evaluate(() => window.__qgDebug?.colours() ?? []);
}

/** 'rgb(r, g, b)' as getComputedStyle writes a '#rrggbb'. */
const rgb = (hex: string) =>
  `rgb(${[1, 3, 5].map((at) => Number.parseInt(hex.slice(at, at + 2), 16)).join(', ')})`;

/** The colours (computed fill, stroke and text colour) of what is drawn in the 2D figures and the panel. */
async function pageColours(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const seen = new Set<string>();
    for (const element of document.querySelectorAll('main svg *, main .panel *, main [style]')) {
      const style = getComputedStyle(element);
      for (const value of [style.fill, style.stroke, style.color, style.backgroundColor])
        seen.add(value);
    }
    return [...seen];
  });
}

/** Counts the WebGL contexts made on canvases in the document (as leaks.spec.ts does). */
async function countContexts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    window.__qgContexts = 0;
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (
      this: HTMLCanvasElement,
      kind: string,
      ...rest: unknown[]
    ) {
      const self = this as unknown as { __qgHasContext?: boolean };
      const context = (original as (...a: unknown[]) => unknown).call(this, kind, ...rest);
      if (context && !self.__qgHasContext && kind.startsWith('webgl') && this.isConnected) {
        self.__qgHasContext = true;
        window.__qgContexts = (window.__qgContexts ?? 0) + 1;
      }
      return context;
    } as typeof original;
  });
}

test('the colour-blind-safe palette recolours the scene in place, and the link keeps it', async ({
  page,
}) => {
  test.slow(); // two page loads and a dozen waits for the scene
  await countContexts(page);
  await gotoApp(page, '?v=1&ch=left&lang=en');
  await expectDebugHook(page);
  expect(await sceneColours(page)).toEqual(
    expect.arrayContaining([STANDARD.q, STANDARD.p, STANDARD.product]),
  );
  const contexts = await page.evaluate(() => window.__qgContexts);
  expect(contexts).toBeGreaterThan(0);
  // The canvas is marked, to tell afterwards whether it is still the same element.
  await page.locator('canvas').evaluate((canvas) => {
    canvas.dataset.before = 'switch';
  });

  const toggle = page.getByRole('button', { name: 'Colour-blind-safe colours' });
  await expect(toggle).toHaveAttribute('aria-pressed', 'false');
  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');
  await expect
    .poll(() => sceneColours(page))
    .toEqual(expect.arrayContaining([SAFE.q, SAFE.p, SAFE.product]));
  const colours = await sceneColours(page);
  expect(colours).not.toContain(STANDARD.q);
  expect(colours).not.toContain(STANDARD.product);
  // Recoloured in place: the same canvas, no new WebGL context.
  await expect(page.locator('canvas')).toHaveAttribute('data-before', 'switch');
  expect(await page.evaluate(() => window.__qgContexts)).toBe(contexts);
  // The swatches beside the sliders and the coloured numbers of the formulas follow.
  await expect
    .poll(() => pageColours(page))
    .toEqual(expect.arrayContaining([rgb(SAFE.q), rgb(SAFE.product)]));
  expect(await pageColours(page)).not.toContain(rgb(STANDARD.q));

  // The link carries it, and a reload opens with it.
  await expect.poll(() => new URL(page.url()).searchParams.get('palette')).toBe('cb');
  await gotoApp(page, new URL(page.url()).search);
  await expect(page.getByRole('button', { name: 'Colour-blind-safe colours' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  expect(await sceneColours(page)).toEqual(expect.arrayContaining([SAFE.q, SAFE.product]));
});

test('the 2D figures follow the palette, and switching back restores the article’s colours', async ({
  page,
}) => {
  test.slow(); // three chapters and two palette switches
  // The 2D figures: the 2+2 planes beside the scene, and the complex plane.
  await gotoApp(page, '?v=1&ch=left&lang=en&palette=cb');
  await chapterNav(page).getByRole('button', { name: '2+2 planes' }).click();
  await expect
    .poll(() => pageColours(page))
    .toEqual(expect.arrayContaining([rgb(SAFE.q), rgb(SAFE.p), rgb(SAFE.product)]));
  expect(await pageColours(page)).not.toContain(rgb(STANDARD.product));
  await chapterNav(page).getByRole('button', { name: 'Complex numbers' }).click();
  await expect(chapterTitle(page)).toContainText('Complex numbers');
  await expect
    .poll(() => pageColours(page))
    .toEqual(expect.arrayContaining([rgb(SAFE.q), rgb(SAFE.product)]));

  // And back: the article's colours, and no palette in the link.
  await page.getByRole('button', { name: 'Colour-blind-safe colours' }).click();
  await expect.poll(() => pageColours(page)).toEqual(expect.arrayContaining([rgb(STANDARD.q)]));
  await expect.poll(() => new URL(page.url()).searchParams.has('palette')).toBe(false);
});

test('without WebGL the flat picture follows the palette too', async ({ page }) => {
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (
      this: HTMLCanvasElement,
      kind: string,
      ...rest: unknown[]
    ) {
      if (kind.startsWith('webgl') || kind === 'experimental-webgl') return null;
      return (original as (...a: unknown[]) => unknown).call(this, kind, ...rest);
    } as typeof original;
  });
  await gotoApp(page, '?v=1&ch=left&lang=ru&palette=cb');
  const flat = page.getByTestId('static-figure');
  await expect(flat).toBeVisible();
  const strokes = () =>
    flat.evaluate((svg) => [...svg.querySelectorAll('*')].map((e) => getComputedStyle(e).stroke));
  await expect.poll(strokes).toEqual(expect.arrayContaining([rgb(SAFE.q), rgb(SAFE.product)]));
  expect(await strokes()).not.toContain(rgb(STANDARD.q));
  await page.getByRole('button', { name: 'Цвета для дальтоников' }).click();
  await expect
    .poll(strokes)
    .toEqual(expect.arrayContaining([rgb(STANDARD.q), rgb(STANDARD.product)]));
});
