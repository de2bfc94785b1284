import { copyFile, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { FrameLocator, Page } from '@playwright/test';
import { type RunningServer, startServer } from '../scripts/serve-dist.mjs';
import { expect, test } from './fixtures';

// A real reveal.js 6 deck (white theme, 1024×768), served from another origin than the figure,
// driven only by the keys a clicker sends. After a pointer interaction inside an embed (a slider
// drag, an orbit), the deck's keys must still reach the deck; a lecture embed steps through its
// states first and then hands the key on.

const REVEAL = resolve('node_modules/reveal.js/dist');
const STEPS = ['v=1&ch=left&phi=10', 'v=1&ch=left&phi=50', 'v=1&ch=left&phi=90'];
const BASE = 'v=1&ch=left&phi=40&n=0,0,1&theta=90&m=1,0,0';

/** One slide per kind of embed. */
const KINDS = [
  { name: 'controls shown', query: `${BASE}&embed=1` },
  { name: 'figure only', query: `${BASE}&embed=1&controls=0` },
  { name: 'locked', query: `${BASE}&embed=1&lock=1` },
  {
    name: 'lecture',
    query: `${BASE}&embed=1&controls=0&seq=${encodeURIComponent(STEPS.join('|'))}`,
  },
  { name: 'Russian', query: `${BASE}&embed=1&lang=ru` },
  // On the white slide, for a projector: light, and half as large again.
  { name: 'light theme', query: `${BASE}&embed=1&controls=0&theme=light&scale=1.5` },
] as const;

/** Labels must read from the back of a lecture hall: at least this tall on screen, in CSS px. */
const MIN_LABEL_PX = 18;

function deckPage(appUrl: string): string {
  const slides = KINDS.map(
    (kind, i) => `<section><h2>${kind.name}</h2>
      <iframe id="figure-${i}" title="${kind.name}" src="${appUrl}?${kind.query.replace(/&/g, '&amp;')}"
        style="width:900px;height:560px;border:0"></iframe></section>`,
  ).join('\n');
  return `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,">
    <link rel="stylesheet" href="reveal.css"><link rel="stylesheet" href="white.css"></head>
    <body><div class="reveal"><div class="slides">${slides}</div></div>
    <script src="reveal.js"></script>
    <script>Reveal.initialize({ hash: false, width: 1024, height: 768, transition: 'none' });</script>
    </body></html>`;
}

let deck: RunningServer;
let deckDir: string;

test.beforeAll(async ({ baseURL }) => {
  deckDir = await mkdtemp(join(tmpdir(), 'qg-deck-'));
  await copyFile(join(REVEAL, 'reveal.js'), join(deckDir, 'reveal.js'));
  await copyFile(join(REVEAL, 'reveal.css'), join(deckDir, 'reveal.css'));
  await copyFile(join(REVEAL, 'theme/white.css'), join(deckDir, 'white.css'));
  await writeFile(join(deckDir, 'index.html'), deckPage(baseURL ?? ''));
  // Another port of the same loopback address: another origin, as a lecturer's deck would be.
  deck = await startServer({ port: 0, dir: deckDir, base: '/deck/', quiet: true });
});

test.afterAll(async () => {
  await deck?.close();
  if (deckDir) await rm(deckDir, { recursive: true, force: true });
});

const slideIndex = (page: Page) =>
  page.evaluate(
    () => (window as unknown as { Reveal: { getIndices(): { h: number } } }).Reveal.getIndices().h,
  );

/** The slide's figure, once it has drawn its first frame. */
async function figure(page: Page, i: number): Promise<FrameLocator> {
  const frame = page.frameLocator(`#figure-${i}`);
  await expect(frame.locator('html')).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  return frame;
}

/** Drags across the figure's canvas: an orbit, which also puts the focus inside the iframe. */
async function orbit(page: Page, frame: FrameLocator): Promise<void> {
  const box = await frame.locator('canvas').boundingBox();
  if (!box) throw new Error('no canvas');
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 60, y + 20, { steps: 5 });
  await page.mouse.up();
}

test('a deck with one slide per embed kind is driven from start to end by clicker keys', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.goto(deck.url);
  await expect.poll(() => slideIndex(page)).toBe(0);

  // Controls shown: a slider drag, then PageDown goes to the deck, not to the slider.
  let frame = await figure(page, 0);
  const slider = frame.getByRole('slider', { name: 'Quaternion angle φ of q' });
  const box = await slider.boundingBox();
  if (!box) throw new Error('no slider');
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.8, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  const dragged = await slider.inputValue();
  expect(dragged).not.toBe('40');
  // The focused slider still takes its arrows: the figure needs them.
  await page.keyboard.press('ArrowRight');
  await expect(slider).toHaveValue(String(Number(dragged) + 1));
  await page.keyboard.press('PageDown');
  await expect.poll(() => slideIndex(page)).toBe(1);
  await expect(slider).toHaveValue(String(Number(dragged) + 1));

  // Figure only: an orbit, then Space and the arrows belong to the deck.
  frame = await figure(page, 1);
  await orbit(page, frame);
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => slideIndex(page)).toBe(2);

  // Locked: an orbit, then PageDown.
  frame = await figure(page, 2);
  await orbit(page, frame);
  await page.keyboard.press('PageDown');
  await expect.poll(() => slideIndex(page)).toBe(3);

  // A lecture: it opens on step 1, steps to its last state, then hands PageDown to the deck.
  frame = await figure(page, 3);
  const position = frame.getByRole('status', { name: /Step \d of 3/ });
  await expect(position).toHaveText('1 / 3');
  await orbit(page, frame);
  await page.keyboard.press('PageDown');
  await expect(position).toHaveText('2 / 3');
  await page.keyboard.press('PageDown');
  await expect(position).toHaveText('3 / 3');
  expect(await slideIndex(page)).toBe(3);
  await page.keyboard.press('PageDown');
  await expect.poll(() => slideIndex(page)).toBe(4);

  // Russian: an orbit, then PageUp goes back to the lecture, which is at its last step, and
  // PageUp then steps the lecture back.
  frame = await figure(page, 4);
  await orbit(page, frame);
  await page.keyboard.press('PageUp');
  await expect.poll(() => slideIndex(page)).toBe(3);

  // Light theme at scale 1.5: on to the last slide by PageDown, an orbit, and PageDown still
  // reaches the deck (which has no slide after it and stays). Its labels are large on screen.
  await page.keyboard.press('PageDown');
  await expect.poll(() => slideIndex(page)).toBe(4);
  await page.keyboard.press('PageDown');
  await expect.poll(() => slideIndex(page)).toBe(5);
  frame = await figure(page, 5);
  await expect(frame.locator('html')).toHaveAttribute('data-theme', 'light');
  await orbit(page, frame);
  const label = frame.getByText('qp', { exact: true });
  const drawn = await label.boundingBox();
  if (!drawn) throw new Error('no qp label');
  // The font's size as drawn: its CSS size times the deck's scaling of the slide.
  const { size, height } = await label.evaluate((el) => ({
    size: Number.parseFloat(getComputedStyle(el).fontSize),
    height: (el as HTMLElement).offsetHeight,
  }));
  expect(size * (drawn.height / height)).toBeGreaterThanOrEqual(MIN_LABEL_PX);
  await page.keyboard.press('PageUp');
  await expect.poll(() => slideIndex(page)).toBe(4);
});

test('keys=host gives even a focused slider’s arrows to the deck', async ({ page, baseURL }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  await page.goto(deck.url);
  // Replace the first slide's figure by one with keys=host.
  await page.evaluate((src) => {
    const frame = document.getElementById('figure-0') as HTMLIFrameElement;
    frame.src = src;
  }, `${baseURL}?${BASE}&embed=1&keys=host`);
  const frame = await figure(page, 0);
  const slider = frame.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => slideIndex(page)).toBe(1);
  await expect(slider).toHaveValue('40');
});
