import type { Page, Route } from '@playwright/test';
import { chapterTitle, expect, test } from './fixtures';

/**
 * What a first visit of a chapter's link fetches, and in what order (build/chapterPreload.ts,
 * the manifest's `parts` and `scene`): the panel does not wait for three.js, and three.js does
 * not share the link with the entry.
 */

// The app's service worker would answer from its cache, past the routes below.
test.use({ serviceWorkers: 'block' });

/** three.js's chunk (its name is the bundler's), known by a message of its WebGL renderer. */
const isThree = (body: string) => body.includes('THREE.WebGLRenderer');

/** A promise to hold responses on, and the call that lets them go. */
function gate(): { readonly released: Promise<void>; readonly release: () => void } {
  let release = () => {};
  const released = new Promise<void>((resolve) => {
    release = resolve;
  });
  return { released, release };
}

/** Holds every response for which `hold(url, body)` says so until `released` resolves. */
async function holdScripts(
  page: Page,
  hold: (url: string, body: string) => boolean,
  released: Promise<void>,
): Promise<string[]> {
  const held: string[] = [];
  await page.route(/\/assets\/[^/]+\.js$/, async (route: Route) => {
    const response = await route.fetch();
    const body = await response.text();
    if (hold(route.request().url(), body)) {
      held.push(route.request().url());
      await released;
    }
    await route.fulfill({ response, body });
  });
  return held;
}

test('the chapter’s panel is drawn and works while three.js is still on its way', async ({
  page,
}) => {
  const { released, release } = gate();
  const held = await holdScripts(page, (_url, body) => isThree(body), released);
  await page.goto('./?v=1&ch=left&lang=en&phi=40');
  await expect(chapterTitle(page)).toContainText('Left multiplication');
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  await slider.press('ArrowRight');
  await expect(slider).toHaveValue('41');
  await expect(page.getByTestId('readout-qp')).toBeVisible();
  // The figure's place says that it is coming, and the page is not yet ready.
  await expect(page.locator('.scene-slot')).toContainText('Loading');
  expect(held.length).toBe(1);
  expect(await page.evaluate(() => document.documentElement.dataset.ready)).toBeUndefined();

  release();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.getByRole('img', { name: /^Three arrows/ })).toBeVisible();
  await expect(slider).toHaveValue('41');
});

test('beside the entry, a chapter’s link fetches its panel, its texts and its 3D scene', async ({
  page,
}) => {
  const { released, release } = gate();
  const asked: string[] = [];
  page.on('request', (request) => asked.push(request.url()));
  const threeAsked: string[] = [];
  const entry = /\/assets\/index-[\w-]+\.js$/;
  const held = await holdScripts(
    page,
    (url, body) => {
      if (isThree(body)) threeAsked.push(url);
      return entry.test(url);
    },
    released,
  );
  await page.goto('./?v=1&ch=left&lang=en', { waitUntil: 'commit' });
  // While the entry is held, main.tsx has not run: what comes was asked for by the preload.
  const chunk = (name: string) => new RegExp(`/assets/${name}-[A-Za-z0-9_-]+\\.js$`);
  for (const name of ['left', 'left-texts\\.en', 'left-texts\\.ru', 'left-scene', 'SceneCanvas'])
    await expect
      .poll(() => asked.some((url) => chunk(name).test(url)), { message: name })
      .toBe(true);
  await expect.poll(() => threeAsked.length).toBe(1);
  expect(held).toHaveLength(1);
  release();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  // Nothing was fetched twice.
  const scripts = asked.filter((url) => url.endsWith('.js'));
  expect(scripts.length).toBe(new Set(scripts).size);
});
