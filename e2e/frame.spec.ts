import type { Page } from '@playwright/test';
import { expectDebugHook } from './debug-hook';
import { expect, gotoApp, settle, test } from './fixtures';

type FrameId = 'world' | 'q' | 'p';
const FRAME_IDS: readonly FrameId[] = ['world', 'q', 'p'];

/** The frame buttons (a chapter's text may also hold a glossary term named q-frame). */
const frameSwitch = (page: Page) => page.getByRole('group', { name: 'Frame', exact: true });
const BUTTON: Record<FrameId, string> = { world: 'World', q: 'q-frame', p: 'p-frame' };
const button = (page: Page, frame: FrameId) =>
  frameSwitch(page).getByRole('button', { name: BUTTON[frame], exact: true });

/** Every chapter with a choice of frame, the frames its switch offers, and the one it opens in. */
const CHAPTERS: readonly { id: string; frames: readonly FrameId[]; opensIn: FrameId }[] = [
  { id: 'left', frames: FRAME_IDS, opensIn: 'world' },
  { id: 'right', frames: FRAME_IDS, opensIn: 'world' },
  { id: 'reciprocity', frames: FRAME_IDS, opensIn: 'world' },
  { id: 'frames', frames: FRAME_IDS, opensIn: 'world' },
  { id: 'planes', frames: FRAME_IDS, opensIn: 'q' },
  { id: 'rotation', frames: ['world', 'q'], opensIn: 'world' },
];

// n and m as the links below give them, normalised here: the expected directions in the world.
const N = [-1, 1, 1].map((c) => c / Math.sqrt(3));
const M = [1, 2, 3].map((c) => c / Math.sqrt(14));
const link = (chapter: string, extra = '') =>
  `?v=1&ch=${chapter}&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3${extra}`;

/**
 * The scene objects that show an axis, the first that the chapter draws: its line, its knob, or
 * (for m in the 2+2 planes, which draw no m) the arrow of p, which lies along m for θ = 60°.
 */
const SHOWN_BY = { n: ['line n', 'axis n of q'], m: ['line m', 'axis m of p', 'tip p'] } as const;

type Point = readonly [number, number, number];

/** The unit direction from the origin to the named scene object, as the scene draws it. */
async function direction(page: Page, names: readonly string[]): Promise<Point> {
  const found = await page.evaluate((candidates) => {
    for (const name of candidates) {
      const p = window.__qgDebug?.worldPoint(name);
      if (p) return [p.x, p.y, p.z] as const;
    }
    return null;
  }, names);
  if (!found) throw new Error(`none of ${names.join(', ')} is in the scene`);
  const length = Math.hypot(...found);
  return [found[0] / length, found[1] / length, found[2] / length];
}

/** The angle between two unit directions, in radians. */
const angleBetween = (a: Point, b: readonly number[]) =>
  Math.acos(Math.min(1, a[0] * (b[0] ?? 0) + a[1] * (b[1] ?? 0) + a[2] * (b[2] ?? 0)));

/**
 * How far the scene is from showing `frame`, in radians: in the world n and m point where the
 * link says; in the q-frame n points along the scene's labelled +z axis; in the p-frame m does.
 */
async function offFrame(page: Page, frame: FrameId): Promise<number> {
  const n = await direction(page, SHOWN_BY.n);
  const m = await direction(page, SHOWN_BY.m);
  if (frame === 'world') return Math.max(angleBetween(n, N), angleBetween(m, M));
  const z = await direction(page, ['axis z']);
  return angleBetween(frame === 'q' ? n : m, z);
}

async function expectShown(page: Page, frame: FrameId): Promise<void> {
  await expect(button(page, frame)).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => offFrame(page, frame)).toBeLessThan(1e-3);
}

const frameParam = (page: Page) => new URL(page.url()).searchParams.get('frame');

test('a link to the 2+2 planes in the world opens in the world and keeps it', async ({ page }) => {
  await gotoApp(page, link('planes', '&frame=world'));
  await expectDebugHook(page);
  await expectShown(page, 'world');
  await expect.poll(() => frameParam(page)).toBe('world');
  await gotoApp(page, new URL(page.url()).search);
  await expectShown(page, 'world');
});

for (const chapter of CHAPTERS) {
  test(`${chapter.id}: each frame is shown as named and survives the link`, async ({ page }) => {
    await gotoApp(page, link(chapter.id));
    await expectDebugHook(page);
    await expectShown(page, chapter.opensIn);
    for (const frame of chapter.frames) {
      await button(page, frame).click();
      await expectShown(page, frame);
      await expect.poll(() => frameParam(page)).toBe(frame === chapter.opensIn ? null : frame);
      // The written link, opened afresh, shows the same frame.
      const written = new URL(page.url()).search;
      await gotoApp(page, written);
      await expectShown(page, frame);
      await expect.poll(() => new URL(page.url()).search).toBe(written);
    }
  });
}

test('switching frames turns the scene through the frames between, to the end', async ({
  page,
}) => {
  await gotoApp(page, link('right'));
  await expectDebugHook(page);
  const start = await offFrame(page, 'q');
  expect(start).toBeGreaterThan(0.1);
  await button(page, 'q').click();
  // Part of the way: neither where it was nor yet in the q-frame.
  await expect
    .poll(async () => {
      const off = await offFrame(page, 'q');
      return off > 1e-3 && off < start - 1e-3;
    })
    .toBe(true);
  await expectShown(page, 'q');
});

test('with reduced motion the switch jumps to the new frame', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await gotoApp(page, link('reciprocity'));
  await expectDebugHook(page);
  await button(page, 'p').click();
  await settle(page);
  expect(await offFrame(page, 'p')).toBeLessThan(1e-3);
  await button(page, 'q').click();
  await settle(page);
  expect(await offFrame(page, 'q')).toBeLessThan(1e-3);
});

test('a frame that the chapter does not offer is refused by name', async ({ page }) => {
  await gotoApp(page, link('rotation', '&frame=p'));
  await expect(page.getByRole('status').filter({ hasText: 'frame' }).first()).toContainText(
    'world, q',
  );
  await expectShown(page, 'world');
});
