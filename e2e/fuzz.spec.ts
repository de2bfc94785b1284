import { registry } from '../src/chapters/registry';
import { expectDebugHook } from './debug-hook';
import { chapterNav, expect, gotoApp, test } from './fixtures';

const CHAPTER_IDS = registry.ids;

/** A small seeded generator, so a failing sequence can be replayed. */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

const HOSTILE = [
  'phi=1e999&theta=NaN&n=0,0,0&m=abc&ch=nope&lang=xx&speed=-5&play=banana&hide=sun&cam=1e308,0,0',
  'phi=10&phi=20&phi=30&n=1e-320,0,0&m=-0,-0,1e-300',
  `theta=${'9'.repeat(3000)}&ch=rotation`,
  'ch=frames&step=9&cstep=-1&frame=z&neg=2&z1=99,0&z2=,&seq=%7C%7C%7C',
  'ch=complex&z1=0,0&z2=3,180&lang=ru',
  '%00=%00&<script>=1&ch=planes&phi=-180',
  'ch=unit&phi=180&theta=-180&n=0,1e-15,0&m=0,-1e-15,0',
  'ch=reciprocity&n=1,1,1&m=1,1,1.000000000000001&play=phi,theta',
];

/**
 * No NaN or Infinity on screen, the page's heading in place, and, where the chapter shows its 3D
 * scene, every number in the scene's buffers and transforms finite. Returns whether the scene
 * was checked: a 2D chapter opened from a link never starts the 3D canvas, so it has none.
 */
async function expectHealthy(page: import('@playwright/test').Page): Promise<boolean> {
  await expect(page.locator('body')).not.toContainText(/NaN|Infinity/);
  await expect(page.getByRole('heading', { level: 1 }).first()).toBeAttached();
  if (!(await page.locator('canvas').isVisible())) return false;
  await expectDebugHook(page);
  expect(await page.evaluate(() => window.__qgDebug?.nonFinite())).toBe(0);
  return true;
}

test('hostile links never break the page or put a non-finite number on screen or in a buffer', async ({
  page,
}) => {
  test.setTimeout(600_000);
  let scenesChecked = 0;
  for (const query of HOSTILE) {
    await gotoApp(page, `?v=1&${query}`);
    if (await expectHealthy(page)) scenesChecked++;
  }
  // Every link opens a chapter with a 3D scene but three: the one to complex numbers, a 2D
  // chapter, and the two that name no chapter (or none that exists), which open the welcome page.
  expect(scenesChecked).toBe(HOSTILE.length - 3);
});

test('150 random key presses and clicks leave no error, no NaN, and a canvas that still draws', async ({
  page,
}) => {
  test.setTimeout(600_000);
  const next = random(20261213);
  await gotoApp(page, '?v=1&ch=left&lang=en');
  const keys = [
    'ArrowLeft',
    'ArrowRight',
    'PageUp',
    'PageDown',
    'Home',
    'End',
    ' ',
    'c',
    'v',
    ']',
    '[',
  ];
  // The controls on screen, counted afresh before every action: a click or a key may change the
  // chapter or show and hide controls (a toggle can reveal a comparison with its own switches).
  const sliders = page.locator('main').getByRole('slider');
  const boxes = page.locator('main').getByRole('checkbox');
  // A control that vanished between counting and acting is the test's race, not the page's
  // failure: such an action gives up after a few seconds and the run goes on.
  const act = { timeout: 5_000 };
  let missed = 0;
  const miss = () => {
    missed++;
  };
  for (let i = 0; i < 150; i++) {
    const roll = next();
    const counts = { sliders: await sliders.count(), boxes: await boxes.count() };
    if (roll < 0.5 && counts.sliders > 0) {
      await sliders
        .nth(Math.floor(next() * counts.sliders))
        .press(keys[Math.floor(next() * 6)] ?? 'ArrowRight', act)
        .catch(miss);
    } else if (roll < 0.75 && counts.boxes > 0) {
      await boxes
        .nth(Math.floor(next() * counts.boxes))
        .click(act)
        .catch(miss);
    } else if (roll < 0.92) {
      await page.locator('body').press(keys[Math.floor(next() * keys.length)] ?? 'c');
    } else {
      const id = CHAPTER_IDS[Math.floor(next() * CHAPTER_IDS.length)] ?? 'left';
      await chapterNav(page).getByRole('button').nth(CHAPTER_IDS.indexOf(id)).click();
    }
    if (i % 50 === 49) await expectHealthy(page);
  }
  // Nearly every action found its control: the run exercised the page, not the timeouts.
  expect(missed).toBeLessThan(10);
  await chapterNav(page).getByRole('button', { name: 'Left multiplication' }).click();
  const canvas = page.locator('canvas');
  await expect(canvas).toBeVisible();
  expect(await expectHealthy(page), 'the scene of left multiplication was checked').toBe(true);
  // The canvas still draws: a change of φ changes its pixels.
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  const before = await canvas.screenshot();
  await slider.focus();
  await slider.press('PageUp');
  await expect.poll(async () => (await canvas.screenshot()).equals(before)).toBe(false);
});
