import type { Page } from '@playwright/test';
import { expectDebugHook } from './debug-hook';
import { expect, gotoApp, settle, test } from './fixtures';

/**
 * Labels never cover one another, an arrowhead, a handle or a point's dot (DESIGN.md,
 * Architecture, "Views"). The boxes are read from the page as laid out (getBoundingClientRect of
 * the labels shown), the arrowheads, handles and dots from the scene (their meshes' bounding
 * spheres, projected).
 */

interface Box {
  readonly text: string;
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}
interface Disc {
  readonly name: string;
  readonly x: number;
  readonly y: number;
  readonly r: number;
}

/** Overlaps thinner than this (antialiased edges) are not counted. */
const TOLERANCE = 1;

function boxesMeet(a: Box, b: Box): boolean {
  const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
  return w > TOLERANCE && h > TOLERANCE;
}

function boxCoversDisc(a: Box, d: Disc): boolean {
  const nx = Math.max(a.x, Math.min(d.x, a.x + a.width));
  const ny = Math.max(a.y, Math.min(d.y, a.y + a.height));
  return Math.hypot(d.x - nx, d.y - ny) < d.r - TOLERANCE;
}

/** Every overlap in the figure shown now, named, e.g. "“v₀u” over “y (j)”". */
async function overlaps(page: Page): Promise<string[]> {
  await expectDebugHook(page);
  await settle(page);
  const { boxes, discs } = await page.evaluate(() => {
    const hook = window.__qgDebug;
    return {
      boxes: hook?.labelBoxes() ?? [],
      discs: [
        ...(hook?.screenDiscs('arrowhead') ?? []),
        ...(hook?.screenDiscs('handle') ?? []),
        ...(hook?.screenDiscs('marker') ?? []),
      ],
    };
  });
  expect(boxes.length, 'the figure shows labels').toBeGreaterThan(2);
  const found: string[] = [];
  boxes.forEach((a, i) => {
    for (const b of boxes.slice(i + 1))
      if (boxesMeet(a, b)) found.push(`“${a.text}” over “${b.text}”`);
    for (const d of discs) if (boxCoversDisc(a, d)) found.push(`“${a.text}” over ${d.name}`);
  });
  return found;
}

const PARALLEL = 'n=0.3,-0.4,1&m=0.3,-0.4,1&phi=40&theta=60';

/** Every 3D chapter at its defaults, and the states where labels were seen to collide. */
const CASES: readonly { readonly name: string; readonly query: string }[] = [
  { name: 'algebra', query: 'ch=algebra' },
  { name: 'algebra, parallel axes', query: `ch=algebra&${PARALLEL}` },
  { name: 'algebra, rotated basis', query: 'ch=algebra&view=basis' },
  { name: 'left', query: 'ch=left' },
  { name: 'right', query: 'ch=right' },
  { name: 'reciprocity', query: 'ch=reciprocity' },
  { name: 'special frames', query: 'ch=frames' },
  { name: 'special frames, step 2', query: 'ch=frames&step=2' },
  { name: '2+2 planes', query: 'ch=planes' },
  { name: 'rotation', query: 'ch=rotation' },
  { name: 'rotation, step p q⁻¹', query: 'ch=rotation&cstep=1' },
  { name: 'rotation, step q (p q⁻¹)', query: 'ch=rotation&cstep=2' },
  { name: 'rotation, compared', query: 'ch=rotation&show=compare' },
  { name: 'unit quaternions', query: 'ch=unit' },
  { name: 'unit quaternions with −q', query: 'ch=unit&neg=1' },
  { name: 'the 3-sphere', query: 'ch=sphere' },
  { name: 'the 3-sphere, right fibres', query: 'ch=sphere&rfib=1' },
  { name: 'q and −q, the ball of rotations', query: 'ch=cover&cview=ball' },
  { name: 'q and −q, the ball at 180°', query: 'ch=cover&cview=ball&phi=90' },
  { name: 'slerp, the ball', query: 'ch=slerp' },
  { name: 'slerp, the ball at t = 0.5', query: 'ch=slerp&phi=90' },
  { name: 'slerp, on the 3-sphere', query: 'ch=slerp&sview=sphere' },
  { name: 'euler', query: 'ch=euler' },
  { name: 'euler at the lock', query: 'ch=euler&eb=90' },
  { name: 'euler ZXZ extrinsic at the lock', query: 'ch=euler&eorder=ZXZ&eframe=extrinsic&eb=0' },
];

for (const lang of ['en', 'ru'] as const) {
  for (const { name, query } of CASES) {
    test(`no label covers another, an arrowhead, a handle or a dot: ${name} (${lang})`, async ({
      page,
    }) => {
      await gotoApp(page, `?v=1&${query}&lang=${lang}`);
      expect(await overlaps(page)).toEqual([]);
    });
  }
}

test('labels stay clear of each other on a phone', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await gotoApp(page, `?v=1&ch=algebra&${PARALLEL}&lang=ru`);
  expect(await overlaps(page)).toEqual([]);
});

test('labels are laid out again when the view turns', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=rotation&cstep=1&lang=en&cam=0.5,-4.5,1');
  expect(await overlaps(page)).toEqual([]);
  const box = await page.locator('canvas').boundingBox();
  if (!box) throw new Error('no canvas');
  await page.mouse.move(box.x + box.width / 2, box.y + box.height * 0.8);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 140, box.y + box.height * 0.7, { steps: 6 });
  await page.mouse.up();
  expect(await overlaps(page)).toEqual([]);
});

// The 2+2 planes draw q, p, qp and the turn; the rotation's step panels p, p q⁻¹, q p q⁻¹ and
// the two steps' arcs; each also has its axes' names and the tick 1.
for (const { name, link, planes, count } of [
  {
    name: '2+2 planes',
    link: '?v=1&ch=planes&lang=en',
    planes: ['plane-wz', 'plane-xy'],
    count: 7,
  },
  {
    name: 'rotation steps',
    link: '?v=1&ch=rotation&lang=ru&phi=63&n=0.6,0.64,0.48&theta=35&m=0.2,-0.9,0.39',
    planes: ['steps-wz', 'steps-xy'],
    count: 8,
  },
]) {
  test(`in the ${name}, no text covers another or a point`, async ({ page }) => {
    await gotoApp(page, link);
    for (const plane of planes) {
      const svg = page.getByTestId(plane).getByRole('img');
      await svg.scrollIntoViewIfNeeded();
      const texts = await svg.evaluate((el) =>
        [...el.querySelectorAll('text')].map((t) => {
          const r = t.getBoundingClientRect();
          return {
            text: t.textContent ?? '',
            x: r.left,
            y: r.top,
            width: r.width,
            height: r.height,
          };
        }),
      );
      const dots = await svg.evaluate((el) =>
        [...el.querySelectorAll('[data-point] circle')].map((c) => {
          const r = c.getBoundingClientRect();
          const name = `the point ${c.parentElement?.dataset.point}`;
          return { name, x: r.left + r.width / 2, y: r.top + r.height / 2, r: r.width / 2 };
        }),
      );
      expect(texts.length, plane).toBe(count);
      const found: string[] = [];
      texts.forEach((a, i) => {
        for (const b of texts.slice(i + 1))
          if (boxesMeet(a, b)) found.push(`“${a.text}” over “${b.text}”`);
        for (const d of dots) if (boxCoversDisc(a, d)) found.push(`“${a.text}” over ${d.name}`);
      });
      expect(found, plane).toEqual([]);
    }
  });
}

test('a knob says what it does when hovered or focused, and its arrow keys turn the axis', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=left&lang=en');
  await expectDebugHook(page);
  const shown = async () =>
    (await page.evaluate(() => window.__qgDebug?.labelBoxes() ?? [])).map((b) => b.text);
  expect(await shown()).not.toContain('drag to turn the axis n of q');

  const at = await page.evaluate(() => window.__qgDebug?.screenPoint('axis n of q') ?? null);
  if (!at) throw new Error('no knob n');
  await page.mouse.move(at.x, at.y);
  await expect.poll(shown).toContain('drag to turn the axis n of q');
  expect(await overlaps(page)).toEqual([]);
  await page.mouse.move(at.x + 200, at.y + 200);
  await expect.poll(shown).not.toContain('drag to turn the axis n of q');

  const knob = page.getByRole('button', {
    name: 'Axis m of p: drag the knob, or turn it with the arrow keys',
  });
  await knob.focus();
  await expect.poll(shown).toContain('drag to turn the axis m of p');
  const azimuth = page.getByRole('slider', { name: 'Azimuth of the axis of p' });
  const before = Number(await azimuth.inputValue());
  await page.keyboard.press('ArrowRight');
  await expect(azimuth).toHaveValue(String(before + 5));
  await expect(knob).toBeFocused();
});

test('a focused knob speaks Russian in the Russian page', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=rotation&lang=ru');
  await page
    .getByRole('button', {
      name: 'Ось n кватерниона q: потяните ручку или поворачивайте её стрелками',
    })
    .focus();
  await expect
    .poll(async () =>
      (await page.evaluate(() => window.__qgDebug?.labelBoxes() ?? [])).map((b) => b.text),
    )
    .toContain('потяните, чтобы повернуть ось n кватерниона q');
  expect(await overlaps(page)).toEqual([]);
});
