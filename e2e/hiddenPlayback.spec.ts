import { expectDebugHook } from './debug-hook';
import { chapterNav, chapterTitle, expect, gotoApp, test } from './fixtures';

// What plays must be where a control can pause it: leaving for a chapter without one pauses it.

declare global {
  interface Window {
    __linkWrites?: number;
  }
}

/** Resolves after `count` animation frames of the page: time for a playing scene to draw. */
const animationFrames = (count: number) =>
  new Promise<void>((resolve) => {
    let left = count;
    const tick = () => (--left <= 0 ? resolve() : requestAnimationFrame(tick));
    requestAnimationFrame(tick);
  });

test('φ playing on Left pauses on opening Complex numbers: no frame is drawn, no link written', async ({
  page,
}) => {
  await page.addInitScript(() => {
    window.__linkWrites = 0;
    const replace = history.replaceState.bind(history);
    history.replaceState = (...args: Parameters<History['replaceState']>) => {
      window.__linkWrites = (window.__linkWrites ?? 0) + 1;
      replace(...args);
    };
  });
  await gotoApp(page, '?v=1&ch=left&lang=en&phi=0&n=0,0,1');
  await expectDebugHook(page);
  const frames = () => page.evaluate(() => window.__qgDebug?.render().frame ?? 0);
  await page.getByRole('button', { name: 'Play φ' }).click();
  const playing = await frames();
  await expect.poll(frames).toBeGreaterThan(playing + 5);

  await chapterNav(page)
    .getByRole('button', { name: /^Complex numbers/ })
    .click();
  await expect(chapterTitle(page)).toContainText('Complex numbers');
  const url = new URL(page.url());
  expect(url.searchParams.get('play')).toBeNull();
  const reached = url.searchParams.get('phi');
  expect(reached).not.toBe('0');

  // The switch itself draws (the old scene leaves in the commit that shows the new title, and
  // its frame comes on the next animation frame); from then on nothing may.
  let drawn = -1;
  await expect
    .poll(async () => {
      const before = await frames();
      await page.evaluate(animationFrames, 3);
      drawn = await frames();
      return drawn - before;
    })
    .toBe(0);
  const written = await page.evaluate(() => window.__linkWrites ?? 0);
  await page.evaluate(animationFrames, 60);
  expect(await frames()).toBe(drawn);
  expect(await page.evaluate(() => window.__linkWrites ?? 0)).toBe(written);

  // Back on Left, φ is paused where it had got to.
  await chapterNav(page)
    .getByRole('button', { name: /^Left multiplication/ })
    .click();
  await expect(page.getByRole('button', { name: 'Play φ' })).toHaveAttribute(
    'aria-pressed',
    'false',
  );
  await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue(
    String(Math.round(Number(reached))),
  );
});
