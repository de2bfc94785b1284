import type { Locator, Page } from '@playwright/test';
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

/** The English dictionary, for the names that locate things. */
const en = dictionaries.en;
/** The start of a text with placeholders, as a pattern (the figure's name goes on from there). */
const startOf = (text: string) =>
  new RegExp(`^${text.split('{')[0]?.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}`);

/**
 * Per chapter: whether it has a 3D scene, the name of its main slider (the Worked example has
 * none: its only controls are two radio buttons), and its 2D figures.
 */
const PHONE_LAYOUT: Record<
  string,
  {
    readonly scene: boolean;
    readonly slider: string | null;
    /** Its 2D figures (none in a chapter that has only a 3D scene). */
    readonly figures?: (page: Page) => Locator[];
  }
> = {
  complex: {
    scene: false,
    slider: en['complex.angle'].replace('{name}', 'z₂'),
    figures: (page) => [page.getByRole('group', { name: en['chapter.complex.alt'] })],
  },
  algebra: {
    scene: true,
    slider: en['control.phi'],
    figures: (page) => [page.getByRole('table', { name: en['algebra.table.caption'] })],
  },
  left: { scene: true, slider: en['control.phi'] },
  right: { scene: true, slider: en['control.phi'] },
  reciprocity: { scene: true, slider: en['control.phi'] },
  frames: {
    scene: true,
    slider: en['control.phi'],
    figures: (page) => [
      page.getByRole('group', { name: en['frames.stepper'] }),
      page.getByRole('table', { name: startOf(en['frames.tableCaption']) }),
    ],
  },
  planes: {
    scene: true,
    slider: en['control.phi'],
    figures: (page) => {
      const planes = page.getByRole('figure', { name: startOf(en['planes.figure']) });
      return [planes, planes.getByRole('img').first(), planes.getByRole('img').last()];
    },
  },
  rotation: { scene: true, slider: en['control.phi'] },
  unit: {
    scene: true,
    slider: en['control.phi'],
    figures: (page) => [page.getByRole('img', { name: startOf(en['unit.figure.alt']) })],
  },
  matrices: {
    scene: false,
    slider: en['control.phi'],
    figures: (page) => [page.getByRole('region', { name: en['chapter.matrices.alt'] })],
  },
  sphere: {
    scene: true,
    slider: en['control.phi'],
    figures: (page) => {
      const planes = page.getByRole('figure', { name: en['sphere.plane.figure'] });
      return [planes, planes.getByRole('img').first(), planes.getByRole('img').last()];
    },
  },
  example: {
    scene: false,
    slider: null,
    figures: (page) => [page.getByRole('region', { name: en['chapter.example.alt'] })],
  },
  cover: {
    scene: true,
    slider: en['control.phi'],
    figures: (page) => [page.getByRole('img', { name: startOf(en['cover.figure.alt']) })],
  },
  slerp: {
    scene: true,
    slider: en['slerp.t.label'],
    figures: (page) => [page.getByRole('img', { name: startOf(en['slerp.plot.alt']) })],
  },
  // The converter turns the die by what is pasted: its main control is a text box, not a slider.
  convert: { scene: true, slider: null },
  // The middle angle, the one that brings the gimbal lock (ZYX: pitch).
  euler: {
    scene: true,
    slider: en['euler.angle.second']
      .replace('{symbol}', 'β')
      .replace('{axis}', 'y')
      .replace('{name}', en['euler.angle.pitch']),
  },
};

test('the phone layout table names every chapter', () => {
  expect(Object.keys(PHONE_LAYOUT).sort()).toEqual([...CHAPTER_IDS].sort());
});

/**
 * The part of the viewport the figure can use: below the header, above the chapter panel
 * (with the sheet closed, only its bar shows).
 */
async function visibleArea(page: Page) {
  const header = await page.getByRole('banner').boundingBox();
  const panel = await page.getByRole('complementary', { name: en['app.panel'] }).boundingBox();
  const viewport = page.viewportSize();
  if (!header || !panel || !viewport) throw new Error('no header, panel or viewport');
  const top = header.y + header.height;
  const bottom = Math.min(viewport.height, panel.y);
  return { left: 0, right: viewport.width, top, bottom };
}

/** Whether the point's topmost element is inside the locator's element. */
async function hitsInside(target: Locator, x: number, y: number) {
  return target.evaluate(
    (el, p) => {
      const hit = document.elementFromPoint(p.x, p.y);
      return hit !== null && (el === hit || el.contains(hit));
    },
    { x, y },
  );
}

/** The centre of the part of the locator's box that lies inside the viewport. */
async function visibleCentre(page: Page, target: Locator) {
  const box = await target.boundingBox();
  const viewport = page.viewportSize();
  if (!box || !viewport) throw new Error('no box to look at');
  const left = Math.max(0, box.x);
  const right = Math.min(viewport.width, box.x + box.width);
  const top = Math.max(0, box.y);
  const bottom = Math.min(viewport.height, box.y + box.height);
  expect(right - left, 'some of it is inside the viewport, sideways').toBeGreaterThan(0);
  expect(bottom - top, 'some of it is inside the viewport, up and down').toBeGreaterThan(0);
  return { x: (left + right) / 2, y: (top + bottom) / 2 };
}

for (const chapter of CHAPTER_IDS) {
  const layout = PHONE_LAYOUT[chapter];
  if (!layout) throw new Error(`no phone layout entry for ${chapter}`);

  test(`on a phone the picture is centred and the main slider is beside it: ${chapter}`, async ({
    page,
  }) => {
    await gotoApp(page, `?v=1&ch=${chapter}&lang=en`);
    const area = await visibleArea(page);
    const width = area.right - area.left;
    const height = area.bottom - area.top;
    // The figure keeps most of the screen.
    expect(height).toBeGreaterThan(0.6 * (page.viewportSize()?.height ?? 0));

    const canvas = page.locator('canvas').first();
    if (layout.scene) {
      await expect(canvas).toBeVisible();
      const box = await canvas.boundingBox();
      if (!box) throw new Error('no canvas box');
      const cx = box.x + box.width / 2;
      const cy = box.y + box.height / 2;
      expect(Math.abs(cx - (area.left + width / 2))).toBeLessThanOrEqual(0.1 * width);
      expect(Math.abs(cy - (area.top + height / 2))).toBeLessThanOrEqual(0.15 * height);
      // Nothing covers the canvas's centre.
      expect(await hitsInside(canvas, cx, cy)).toBe(true);
    } else {
      await expect(canvas).toBeHidden();
    }

    // The picture (the canvas, or the chapter's own 2D figure) shows in the visible area...
    const picture = layout.scene ? canvas : layout.figures?.(page)[0];
    if (!picture) throw new Error(`no picture for ${chapter}`);
    const centre = await visibleCentre(page, picture);
    expect(centre.y).toBeGreaterThan(area.top);
    expect(centre.y).toBeLessThan(area.bottom);
    expect(await hitsInside(picture, centre.x, centre.y)).toBe(true);

    // ...while the main slider can be used, without opening anything.
    if (layout.slider !== null) {
      const slider = page.getByRole('slider', { name: layout.slider, exact: true });
      await expect(slider).toBeInViewport();
      const at = await visibleCentre(page, slider);
      expect(await hitsInside(slider, at.x, at.y)).toBe(true);
      const box = await slider.boundingBox();
      expect(box?.height ?? 0).toBeGreaterThanOrEqual(40);
    }
  });

  // Chapters with only a 3D scene have no 2D figure to reach.
  const figuresOf = layout.figures;
  if (!figuresOf) continue;
  test(`on a phone every 2D figure can be scrolled into view, uncovered: ${chapter}`, async ({
    page,
  }) => {
    await gotoApp(page, `?v=1&ch=${chapter}&lang=en`);
    const figures = figuresOf(page);
    for (const figure of figures) {
      await figure.scrollIntoViewIfNeeded();
      await expect(figure).toBeInViewport();
      const centre = await visibleCentre(page, figure);
      expect(await hitsInside(figure, centre.x, centre.y), 'not covered at its centre').toBe(true);
    }
  });
}

test('on a phone the matrices wrap instead of scrolling sideways', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=matrices&lang=ru');
  const figure = page.getByRole('region', { name: dictionaries.ru['chapter.matrices.alt'] });
  await expectFormulasTypeset(figure);
  const formulas = figure.getByTestId('display-formula');
  expect(await formulas.count()).toBeGreaterThanOrEqual(3);
  const overflowing = await figure.evaluate((root) =>
    [root, ...root.querySelectorAll('*')]
      // KaTeX's MathML copy, for screen readers, is clipped to nothing and never seen.
      .filter((el) => !el.closest('.katex-mathml'))
      .filter(
        (el) => el.scrollWidth > el.clientWidth + 1 && getComputedStyle(el).overflowX !== 'visible',
      )
      .map((el) => `${el.tagName}.${el.className}: ${el.scrollWidth} > ${el.clientWidth}`),
  );
  expect(overflowing).toEqual([]);
  // Each formula fits inside the figure, which fits the screen.
  const edges = await formulas.evaluateAll((all) =>
    all.map((el) => ({
      right: el.getBoundingClientRect().right,
      scroll: el.scrollWidth - el.clientWidth,
    })),
  );
  for (const e of edges) {
    expect(e.scroll).toBeLessThanOrEqual(1);
    expect(e.right).toBeLessThanOrEqual(page.viewportSize()?.width ?? 0);
  }
});

test('on a phone the current chapter’s tab is scrolled into view', async ({ page }) => {
  const last = CHAPTER_IDS[CHAPTER_IDS.length - 1];
  if (!last) throw new Error('no chapters');
  await gotoApp(page, `?v=1&ch=${last}&lang=ru`);
  const nav = page.getByRole('navigation', { name: dictionaries.ru['app.chapters'], exact: true });
  const tab = nav.getByRole('button', { name: dictionaries.ru[registry.tab(last)], exact: true });
  await expect(tab).toHaveAttribute('aria-current', 'page');
  await expect(tab).toBeInViewport({ ratio: 1 });
  // The page itself did not scroll sideways to show it.
  expect(await page.evaluate(() => window.scrollX)).toBe(0);
});
