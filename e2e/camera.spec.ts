import type { Page } from '@playwright/test';
import { expectDebugHook } from './debug-hook';
import { expect, gotoApp, settle, test } from './fixtures';

// The camera is framed by the geometry (DESIGN.md, Architecture, "Views"): in every view where
// the q-frame puts q along z, the product must be seen at a real length and apart from q, at
// the defaults and beyond them. Read from the scene through the debug hook, in page pixels.

/** Each view: its link, the arrow that must be seen, and the arrows it must stand apart from. */
const VIEWS = [
  { view: 'Special frames after step 3', link: 'ch=frames&step=3', shown: 'qp', apart: ['q'] },
  { view: '2+2 planes (q-frame)', link: 'ch=planes', shown: 'qp', apart: ['q'] },
  { view: 'Left with frame=q', link: 'ch=left&frame=q', shown: 'qp', apart: ['q'] },
  { view: 'Right with frame=q', link: 'ch=right&frame=q', shown: 'qp', apart: ['q'] },
] as const;

/** The states tried in each view: the defaults, φ far from 40°, and the presets' q and p. */
const STATES = [
  { state: 'the defaults', link: '' },
  { state: 'φ = 90°', link: 'phi=90' },
  { state: 'φ = 10°', link: 'phi=10' },
  { state: 'the worked example preset', link: 'n=-1,1,1&phi=70&m=1,2,3&theta=90' },
  { state: 'the i·j preset', link: 'n=1,0,0&phi=45&m=0,1,0&theta=90' },
  { state: 'the perpendicular preset', link: 'n=0,0,1&phi=40&m=1,0,0&theta=60' },
] as const;

/** The shown arrow keeps at least this fraction of its length on screen (not seen end-on). */
const MIN_SHOWN_FRACTION = 0.35;
/** Degrees between the shown arrow and each other one, on screen. */
const MIN_APART_DEGREES = 12;

interface OnScreen {
  readonly dx: number;
  readonly dy: number;
  /** The drawn length over the length it would have across the line of sight. */
  readonly fraction: number;
}

/** Where the arrows are drawn now, from the origin, in page pixels. */
async function arrowsOnScreen(page: Page, labels: readonly string[]): Promise<OnScreen[]> {
  return page.evaluate((names) => {
    return names.map((name) => {
      const a = window.__qgDebug?.arrowOnScreen(name);
      if (!a) throw new Error(`no arrow ${name} in the scene`);
      const dx = a.tip.x - a.origin.x;
      const dy = a.tip.y - a.origin.y;
      return { dx, dy, fraction: Math.hypot(dx, dy) / (a.length * a.pixelsPerUnit) };
    });
  }, labels);
}

/** Waits until the view has come to rest: the arrows are drawn where they were a frame ago. */
async function atRest(page: Page, labels: readonly string[]): Promise<OnScreen[]> {
  let last = '';
  await expect
    .poll(
      async () => {
        await settle(page);
        const now = JSON.stringify(await arrowsOnScreen(page, labels));
        const still = now === last;
        last = now;
        return still;
      },
      { message: 'the view comes to rest', timeout: 20_000 },
    )
    .toBe(true);
  return JSON.parse(last) as OnScreen[];
}

function degreesBetween(a: OnScreen, b: OnScreen): number {
  const cos = (a.dx * b.dx + a.dy * b.dy) / (Math.hypot(a.dx, a.dy) * Math.hypot(b.dx, b.dy));
  return (Math.acos(Math.min(1, Math.max(-1, cos))) * 180) / Math.PI;
}

async function expectSeenApart(
  page: Page,
  shown: string,
  apart: readonly string[],
  where: string,
): Promise<void> {
  await expectDebugHook(page);
  const [main, ...others] = await atRest(page, [shown, ...apart]);
  if (!main) throw new Error('no arrow read');
  expect(main.fraction, `${shown}’s drawn length, of its full length, in ${where}`).toBeGreaterThan(
    MIN_SHOWN_FRACTION,
  );
  others.forEach((other, i) => {
    expect(
      degreesBetween(main, other),
      `degrees between ${shown} and ${apart[i]} on screen, in ${where}`,
    ).toBeGreaterThan(MIN_APART_DEGREES);
  });
}

for (const { view, link, shown, apart } of VIEWS)
  for (const { state, link: stateLink } of STATES)
    test(`${view}, at ${state}: the product is seen at length and apart from q`, async ({
      page,
    }) => {
      await gotoApp(page, `?v=1&lang=en&${link}${stateLink ? `&${stateLink}` : ''}`);
      await expectSeenApart(page, shown, apart, `${view} at ${state}`);
    });

for (const turn of ['', '&turn=50'])
  test(`Algebra’s rotated basis${turn ? ' half turned' : ''}: k′ = i′j′ is seen at length and apart from i′ and j′`, async ({
    page,
  }) => {
    await gotoApp(page, `?v=1&lang=en&ch=algebra&view=basis${turn}`);
    await expectSeenApart(page, 'k′', ['i′', 'j′'], `the basis turned ${turn || 'whole'}`);
  });

/** The link's camera (cam=), or null when the view is the one framed by the geometry. */
const camOf = (url: string) => new URL(url).searchParams.get('cam');

/** Drags on the canvas from its centre by (dx, dy) px: an orbit. */
async function orbit(page: Page, dx: number, dy: number): Promise<void> {
  const box = await page.getByRole('img', { name: /^Three arrows/ }).boundingBox();
  if (!box) throw new Error('the canvas has no box');
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 10 });
  await page.mouse.up();
}

/** Where the knob of p's axis is drawn: it moves with the camera, not with φ. */
async function knobM(page: Page): Promise<{ x: number; y: number }> {
  await settle(page);
  const point = await page.evaluate(() => window.__qgDebug?.screenPoint('axis m of p') ?? null);
  if (!point) throw new Error('no knob of m');
  return point;
}

test('the framed camera stays while φ moves; an orbit stays until the frame changes', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&lang=en&ch=left&frame=q');
  await expectDebugHook(page);
  const framed = await knobM(page);
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect.poll(() => new URL(page.url()).searchParams.get('phi')).toBe('45');
  // The knob of m stays where it was drawn, to well below a pixel (the camera did not move).
  const still = await knobM(page);
  expect(Math.hypot(still.x - framed.x, still.y - framed.y)).toBeLessThan(0.01);
  expect(camOf(page.url())).toBeNull();

  // An orbit is written to the link and kept while φ moves.
  await orbit(page, 140, 30);
  await expect.poll(() => camOf(page.url())).not.toBeNull();
  const cam = camOf(page.url());
  const orbited = await knobM(page);
  expect(Math.hypot(orbited.x - framed.x, orbited.y - framed.y)).toBeGreaterThan(20);
  await slider.focus();
  await slider.press('ArrowRight');
  await expect.poll(() => new URL(page.url()).searchParams.get('phi')).toBe('46');
  expect(camOf(page.url())).toBe(cam);
  const kept = await knobM(page);
  expect(Math.hypot(kept.x - orbited.x, kept.y - orbited.y)).toBeLessThan(0.01);

  // Another frame is another picture: the orbit is let go and the view framed for it.
  await page.getByRole('group', { name: 'Frame' }).getByRole('button', { name: 'World' }).click();
  await expect.poll(() => camOf(page.url())).toBeNull();
  await expectSeenApart(page, 'qp', ['q', 'p'], 'the world frame after an orbit');
});

test('Reset view returns to the camera a link without cam= opens with', async ({ page }) => {
  const link = '?v=1&lang=en&ch=left&frame=q&phi=70';
  await gotoApp(page, link);
  await expectDebugHook(page);
  const labels = ['q', 'p', 'qp'];
  const framed = await atRest(page, labels);
  await orbit(page, -160, 60);
  await expect.poll(() => camOf(page.url())).not.toBeNull();
  const orbited = await atRest(page, labels);
  expect(orbited).not.toEqual(framed);
  await page.getByRole('button', { name: 'Reset view' }).click();
  await expect.poll(() => camOf(page.url())).toBeNull();
  const reset = await atRest(page, labels);
  reset.forEach((arrow, i) => {
    const before = framed[i] as OnScreen;
    expect(Math.abs(arrow.dx - before.dx), `${labels[i]} across`).toBeLessThan(1);
    expect(Math.abs(arrow.dy - before.dy), `${labels[i]} up`).toBeLessThan(1);
  });
});
