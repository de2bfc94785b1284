import { formatQuat } from '../src/components/format';
import { degToRad, fromPolar, mul, vec3 } from '../src/quaternion';
import { PALETTES } from '../src/scene/palette';

const PALETTE = PALETTES.default;

import { allMessages } from '../tests/messages';
import { expectDebugHook } from './debug-hook';
import { chapterTitle, expect, gotoApp, settle, test } from './fixtures';
import { pixelsOfColours } from './pixels';
import { readQuat } from './readouts';

const dictionaries = await allMessages();

// The `pageProblems` fixture (automatic) fails these tests on any console error, uncaught page
// error, or request to a non-localhost origin.

const { en } = dictionaries;

// A fixed state, so that the expected numbers come from the core and not from the page. The
// labels are hidden: they are text over the canvas in the objects' colours, and the colours
// counted below must come from WebGL.
const STATE = '?v=1&ch=left&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3&hide=labels';
/** Summed |ΔR| + |ΔG| + |ΔB| a pixel may be from a colour and still count as of that colour. */
const COLOUR_TOLERANCE = 80;

test('loads from a sub-path, at the sub-path', async ({ page, baseURL }) => {
  await gotoApp(page);
  expect(new URL(page.url()).pathname).toBe(new URL(baseURL ?? '').pathname);
  await expect(page.getByRole('heading', { level: 1 })).toHaveText(en['app.title']);
});

test('shows the chapter’s title and its product with the numbers the core computes', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  await expect(chapterTitle(page)).toContainText(en['chapter.left.title']);
  const expected = mul(
    fromPolar(vec3(-1, 1, 1), degToRad(40)),
    fromPolar(vec3(1, 2, 3), degToRad(60)),
  );
  const readout = page.getByTestId('readout-qp');
  await expect(readout).toBeVisible();
  await expect(readout.getByRole('definition')).toHaveText(formatQuat(expected));
  const shown = await readQuat(readout);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key], key).toBeCloseTo(expected[key], 12);
});

test('the canvas draws q, p and qp in their colours over the background', async ({ page }) => {
  await gotoApp(page, STATE);
  await settle(page);
  const canvas = page.getByRole('img', { name: en['app.sceneAlt'] });
  const png = await canvas.screenshot();
  const box = await canvas.boundingBox();
  const area = (box?.width ?? 0) * (box?.height ?? 0);
  expect(area).toBeGreaterThan(100_000);
  // The arrows are shaded, and qp is seen through the translucent cylinder: their pixels are
  // within COLOUR_TOLERANCE of their colours, which no other object of the scene comes near.
  const [background = 0, product = 0, q = 0, p = 0] = await pixelsOfColours(
    page,
    png,
    [PALETTE.background, PALETTE.product, PALETTE.q, PALETTE.p],
    COLOUR_TOLERANCE,
  );
  // Mostly background, and each arrow (a line 1.5 px wide, with its head) is there.
  expect(background / area).toBeGreaterThan(0.5);
  expect(product, 'pixels of qp’s colour').toBeGreaterThan(50);
  expect(q, 'pixels of q’s colour').toBeGreaterThan(50);
  expect(p, 'pixels of p’s colour').toBeGreaterThan(50);
  // What it drew is finite: no NaN or Infinity in a vertex buffer or a transform.
  await expectDebugHook(page);
  expect(await page.evaluate(() => window.__qgDebug?.nonFinite())).toBe(0);
});
