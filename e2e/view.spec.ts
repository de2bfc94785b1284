import type { Locator, Page } from '@playwright/test';
import { PALETTES } from '../src/scene/palette';

const PALETTE = PALETTES.default;

import { expect, gotoApp, settle, test } from './fixtures';
import { differingPixels, pixelsOfColours } from './pixels';

// Labels hidden: they are text over the canvas in the objects' colours, and the colours counted
// below must come from WebGL.
const STATE = '?v=1&ch=left&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3&hide=labels';
/** Summed |ΔR| + |ΔG| + |ΔB| a pixel may be from a colour and still count (as in smoke.spec). */
const COLOUR_TOLERANCE = 80;

/** Fails unless the canvas shows each of q, p and qp: the figure is in view. */
async function expectFigureInView(page: Page, canvas: Locator, after: string): Promise<void> {
  await settle(page);
  const counts = await pixelsOfColours(
    page,
    await canvas.screenshot(),
    [PALETTE.q, PALETTE.p, PALETTE.product],
    COLOUR_TOLERANCE,
  );
  for (const [name, count] of [
    ['q', counts[0]],
    ['p', counts[1]],
    ['qp', counts[2]],
  ] as const) {
    expect(count, `pixels of ${name}’s colour after ${after}`).toBeGreaterThan(30);
  }
}

/** Drags on the canvas from its centre by (dx, dy) px, in steps, with one mouse button. */
async function drag(
  page: Page,
  canvas: Locator,
  dx: number,
  dy: number,
  button: 'left' | 'right',
): Promise<void> {
  const box = await canvas.boundingBox();
  if (!box) throw new Error('the canvas has no box');
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down({ button });
  await page.mouse.move(x + dx, y + dy, { steps: 20 });
  await page.mouse.up({ button });
}

test.describe('the figure never leaves the view', () => {
  test('a long right-drag does not move the figure away; the link reopens to the same view', async ({
    page,
  }) => {
    await gotoApp(page, STATE);
    const canvas = page.getByRole('img', { name: /^Three arrows/ });
    await expectFigureInView(page, canvas, 'loading');
    await drag(page, canvas, 780, 0, 'right');
    await expectFigureInView(page, canvas, 'a 780 px right-drag');
    // An orbit, then the link: it holds all there is to the view.
    await drag(page, canvas, 120, 40, 'left');
    await expect.poll(() => page.url()).toContain('cam=');
    await settle(page);
    const shown = await canvas.screenshot();
    await gotoApp(page, new URL(page.url()).search);
    await settle(page);
    expect(await differingPixels(page, shown, await canvas.screenshot())).toBeLessThan(0.002);
  });

  test('wheel storms and a left-drag out of the window keep the figure in view', async ({
    page,
  }) => {
    await gotoApp(page, STATE);
    const canvas = page.getByRole('img', { name: /^Three arrows/ });
    const box = await canvas.boundingBox();
    if (!box) throw new Error('the canvas has no box');
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    for (let i = 0; i < 40; i++) await page.mouse.wheel(0, 2000);
    await expectFigureInView(page, canvas, 'zooming out');
    for (let i = 0; i < 40; i++) await page.mouse.wheel(0, -2000);
    await expectFigureInView(page, canvas, 'zooming in');
    // Out of the window to the left and above, released there.
    await drag(page, canvas, -(box.x + box.width), -(box.y + box.height), 'left');
    await expectFigureInView(page, canvas, 'a drag out of the window');
    await drag(page, canvas, 300, 900, 'left');
    await expectFigureInView(page, canvas, 'a drag out of the window, down');
  });
});
