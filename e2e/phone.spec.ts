import { registry } from '../src/chapters/registry';
import { allMessages } from '../tests/messages';
import { expect, expectFormulasTypeset, gotoApp, test } from './fixtures';

const CHAPTER_IDS = registry.ids;
const dictionaries = await allMessages();

test.use({
  viewport: { width: 390, height: 844 },
  hasTouch: true,
  isMobile: true,
  deviceScaleFactor: 2,
});

for (const chapter of CHAPTER_IDS) {
  test(`nothing overflows horizontally on a phone: ${chapter}`, async ({ page }) => {
    await gotoApp(page, `?v=1&ch=${chapter}`);
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
  });
}

test('the worked example’s formulas break into lines on a phone rather than run off the side', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=example&lang=ru');
  const steps = page.getByRole('region', { name: dictionaries.ru['chapter.example.alt'] });
  await expectFormulasTypeset(steps);
  const formulas = steps.getByTestId('display-formula');
  const widths = await formulas.evaluateAll((all) =>
    all.map((el) => ({ scroll: el.scrollWidth, client: el.clientWidth, lines: el.clientHeight })),
  );
  expect(widths.length).toBeGreaterThanOrEqual(9);
  for (const w of widths) expect(w.scroll).toBeLessThanOrEqual(w.client);
  // At this width the longer ones take more than one line.
  const tallest = Math.max(...widths.map((w) => w.lines));
  const lowest = Math.min(...widths.map((w) => w.lines));
  expect(tallest).toBeGreaterThan(1.6 * lowest);
});

test('the controls open in a sheet, and sliders are large enough for a finger', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=left');
  await page.getByRole('button', { name: 'Show controls' }).tap();
  await expect(page.getByRole('button', { name: 'Hide controls' })).toHaveAttribute(
    'aria-expanded',
    'true',
  );
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  expect(box?.height ?? 0).toBeGreaterThanOrEqual(40);
});

/** The camera position the link carries, and its distance from the origin. */
async function cameraOf(page: import('@playwright/test').Page) {
  const cam = new URL(page.url()).searchParams.get('cam');
  const [x = Number.NaN, y = Number.NaN, z = Number.NaN] = (cam ?? '').split(',').map(Number);
  return { x, y, z, distance: Math.hypot(x, y, z) };
}

type Point = { readonly x: number; readonly y: number };

/** One touch gesture, through Chromium's own input pipeline: fingers move from `from` to `to`. */
async function touchGesture(
  page: import('@playwright/test').Page,
  from: readonly Point[],
  to: readonly Point[],
  steps = 12,
) {
  const cdp = await page.context().newCDPSession(page);
  const at = (t: number) =>
    from.map((f, i) => {
      const g = to[i] ?? f;
      return { x: f.x + (g.x - f.x) * t, y: f.y + (g.y - f.y) * t, id: i, radiusX: 4, radiusY: 4 };
    });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let s = 1; s <= steps; s++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(s / steps) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

test('one finger orbits the camera and two fingers pinch to zoom', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left&cam=0,-5,2');
  const start = await cameraOf(page);
  expect(start.distance).toBeCloseTo(Math.hypot(5, 2), 4);
  const box = await page.locator('canvas').first().boundingBox();
  if (!box) throw new Error('no canvas on the phone layout');
  const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };

  // A horizontal swipe turns the camera about the origin: the direction changes, the distance does not.
  await touchGesture(page, [{ x: c.x - 70, y: c.y }], [{ x: c.x + 70, y: c.y }]);
  await expect.poll(async () => (await cameraOf(page)).x, { timeout: 5000 }).not.toBeCloseTo(0, 2);
  const orbited = await cameraOf(page);
  expect(orbited.distance).toBeCloseTo(start.distance, 3);
  const turned = Math.acos(
    (orbited.x * start.x + orbited.y * start.y + orbited.z * start.z) /
      (orbited.distance * start.distance),
  );
  expect(turned).toBeGreaterThan(0.3);

  // Two fingers spreading apart bring the camera closer; pinching them together moves it away.
  const pinch = (fromGap: number, toGap: number) =>
    touchGesture(
      page,
      [
        { x: c.x - fromGap / 2, y: c.y },
        { x: c.x + fromGap / 2, y: c.y },
      ],
      [
        { x: c.x - toGap / 2, y: c.y },
        { x: c.x + toGap / 2, y: c.y },
      ],
    );
  await pinch(60, 240);
  await expect
    .poll(async () => (await cameraOf(page)).distance, { timeout: 5000 })
    .toBeLessThan(orbited.distance * 0.8);
  const closer = await cameraOf(page);
  await pinch(240, 60);
  await expect
    .poll(async () => (await cameraOf(page)).distance, { timeout: 5000 })
    .toBeGreaterThan(closer.distance * 1.25);
  // The page itself did not scroll or zoom under the gesture.
  expect(await page.evaluate(() => [window.scrollX, window.visualViewport?.scale ?? 1])).toEqual([
    0, 1,
  ]);
});
