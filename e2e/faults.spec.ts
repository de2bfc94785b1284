import type { Page } from '@playwright/test';
import { registry } from '../src/chapters/registry';
import {
  chapterFigure,
  chapterNav,
  chapterTitle,
  expect,
  expectFormulasTypeset,
  gotoApp,
  test,
} from './fixtures';
import { differingPixels } from './pixels';

test('a lost WebGL context is said in words, and the scene comes back by itself', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=left&lang=en');
  const canvas = page.locator('canvas');
  const before = await canvas.screenshot();
  await page.evaluate(() => {
    const gl = document.querySelector('canvas')?.getContext('webgl2');
    const ext = gl?.getExtension('WEBGL_lose_context');
    (window as unknown as { __ext: unknown }).__ext = ext;
    ext?.loseContext();
  });
  await expect(page.getByRole('status').filter({ hasText: 'interrupted' })).toBeVisible();
  await page.evaluate(() =>
    (window as unknown as { __ext: { restoreContext(): void } }).__ext.restoreContext(),
  );
  await expect(page.getByRole('status').filter({ hasText: 'interrupted' })).toBeHidden();
  // It draws again: the same picture, and it still follows the sliders. (A restored context once
  // drew the scene one pixel lower, as three left its viewport at the buffer's size: 1.5% of
  // the pixels then differed. Colour noise below the threshold of differingPixels is allowed.)
  await expect
    .poll(async () => differingPixels(page, before, await canvas.screenshot()), {
      timeout: 15_000,
    })
    .toBe(0);
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  await slider.press('PageUp');
  await expect.poll(async () => (await canvas.screenshot()).equals(before)).toBe(false);
});

/** Makes every WebGL context fail to start, as in a browser with WebGL turned off. */
async function disableWebgl(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (
      this: HTMLCanvasElement,
      kind: string,
      ...rest: unknown[]
    ) {
      if (kind.startsWith('webgl') || kind === 'experimental-webgl') return null;
      return (original as (...a: unknown[]) => unknown).call(this, kind, ...rest);
    } as typeof original;
  });
}

test.describe('without WebGL', () => {
  test('Play moves φ and the flat picture; the slider keys step as usual; nothing is logged', async ({
    page,
  }) => {
    await disableWebgl(page);
    await gotoApp(page, '?v=1&ch=left&lang=en&phi=40');
    await expect(
      page.getByRole('alert').filter({ hasText: 'could not start WebGL' }),
    ).toBeVisible();
    const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
    const flat = page.getByTestId('static-figure');
    const tip = () => flat.getByTestId('static-arrow-product').locator('line').getAttribute('x2');
    const tipBefore = await tip();
    await page.getByRole('button', { name: 'Play φ' }).click();
    await expect(page.getByRole('button', { name: 'Pause φ' })).toBeVisible();
    await expect(slider).not.toHaveValue('40');
    await expect.poll(tip).not.toBe(tipBefore);
    await page.getByRole('button', { name: 'Pause φ' }).click();
    const paused = Number(await slider.inputValue());
    await slider.focus();
    for (let i = 0; i < 7; i++) await slider.press('ArrowLeft');
    await expect(slider).toHaveValue(String(paused - 7));
  });

  test('the page still teaches: a message, the controls, the numbers and the formulas', async ({
    page,
  }) => {
    await disableWebgl(page);
    await gotoApp(page, '?v=1&ch=left&lang=en');
    await expect(
      page.getByRole('alert').filter({ hasText: 'could not start WebGL' }),
    ).toBeVisible();
    const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
    await slider.focus();
    await slider.press('ArrowRight');
    await expect(slider).toHaveValue('41');
    await expect(page.getByTestId('readout-qp').locator('dd')).not.toContainText('NaN');

    // A static picture in the 3D view's place: the arrows drawn flat, with the path of qp,
    // following the controls; and the (w, z) and (x, y) planes of the same state.
    const flat = page.getByTestId('static-figure');
    await expect(flat).toBeVisible();
    await expect(flat).toHaveAttribute('role', 'img');
    await expect(flat.getByTestId('static-trace')).toHaveCount(1);
    const tip = () => flat.getByTestId('static-arrow-product').locator('line').getAttribute('x2');
    const before = await tip();
    for (let i = 0; i < 20; i++) await slider.press('ArrowRight');
    await expect.poll(tip).not.toBe(before);
    await expect(page.getByTestId('plane-wz')).toBeVisible();
    await expect(page.getByTestId('plane-xy')).toBeVisible();
    await expect(chapterFigure(page, 'Left multiplication')).not.toContainText('NaN');

    // q = 1 has no vector part: it is said, not drawn as a zero-length arrow.
    await page.getByRole('combobox', { name: 'Presets' }).selectOption('qOne');
    await expect(flat.getByTestId('static-arrow-q')).toHaveCount(0);
    await expect(page.getByText('Not drawn, because its vector part is zero: q')).toBeVisible();

    // The rotation chapter draws q p q⁻¹ on its circle; its own words are in Russian too.
    await chapterNav(page).getByRole('button', { name: 'Rotation q p q⁻¹' }).click();
    await expect(flat.getByText('qpq⁻¹')).toBeVisible();
    await page.getByRole('button', { name: 'Русский' }).click();
    await expect(page.getByText('Та же картинка в плоском виде', { exact: false })).toBeVisible();
    await page.screenshot({ path: test.info().outputPath('no-webgl.png') });
  });
});

test.describe('without WebGL, in the slerp chapter', () => {
  test('its own flat picture: the ball of rotations with the ways, following t', async ({
    page,
  }) => {
    await disableWebgl(page);
    await gotoApp(page, '?v=1&ch=slerp&lang=en&phi=90');
    const flat = page.getByTestId('static-figure');
    await expect(flat).toBeVisible();
    await expect(flat).toHaveAttribute('aria-label', /ball of rotations/);
    // Not the arrows of q, p and a product, which this chapter does not draw.
    await expect(flat.getByTestId('static-arrow-product')).toHaveCount(0);
    await expect(flat.getByTestId('slerp-flat-path-short')).not.toHaveCount(0);
    await expect(flat.getByTestId('slerp-flat-q0')).toBeVisible();
    const point = () => flat.getByTestId('slerp-flat-short').locator('circle').getAttribute('cx');
    const before = await point();
    const time = page.getByRole('textbox', { name: 'Time t, from 0 to 1' });
    await time.fill('0.9');
    await time.press('Enter');
    await expect.poll(point).not.toBe(before);
    await expect(page.locator('body')).not.toContainText('NaN');
  });
});

test.describe('a chapter that fails', () => {
  // The app's service worker would answer from its cache, past the route below.
  test.use({
    serviceWorkers: 'block',
    allowedConsoleErrors: [/broken on purpose|dynamically imported module|rotation-/i],
  });

  test('says so in its place, and the header, the other chapters and their controls keep working', async ({
    page,
  }) => {
    // The rotation chapter's code throws as it is evaluated: the same path as a chunk that
    // cannot be fetched, or one broken by a bad deploy.
    await page.route(/\/assets\/rotation-[A-Za-z0-9_-]+\.js$/, (route) =>
      route.fulfill({
        contentType: 'text/javascript',
        body: "throw new Error('broken on purpose');",
      }),
    );
    await gotoApp(page, '?v=1&ch=left&lang=en');
    const nav = chapterNav(page);
    await nav.getByRole('button', { name: 'Rotation q p q⁻¹' }).click();
    await expect(page.getByRole('alert').filter({ hasText: 'could not be loaded' })).toBeVisible();
    await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
    await expect(nav.getByRole('button')).toHaveCount(registry.ids.length);
    // Another chapter opens and answers the keyboard as usual.
    await nav.getByRole('button', { name: 'Left multiplication' }).click();
    await expect(page.getByRole('alert').filter({ hasText: 'could not be loaded' })).toBeHidden();
    const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
    await slider.focus();
    await slider.press('ArrowRight');
    await expect(slider).toHaveValue('41');
    await expect(page.getByTestId('readout-qp').locator('dd')).not.toContainText('NaN');
  });
});

test.describe('a chunk that fails to load', () => {
  // The app's service worker would answer from its cache, past the routes below.
  test.use({
    serviceWorkers: 'block',
    allowedConsoleErrors: [/Failed to load resource|net::ERR_FAILED/],
  });

  /** Fails every request for the chunk `name` while `failing()` says so. */
  async function failChunk(page: Page, name: string, failing: () => boolean): Promise<void> {
    await page.route(new RegExp(`/assets/${name}-[A-Za-z0-9_-]+\\.js$`), (route) =>
      failing() ? route.abort('failed') : route.continue(),
    );
  }

  test('KaTeX: formulas are readable text meanwhile, and are typeset once it loads', async ({
    page,
    context,
  }) => {
    let failing = true;
    await failChunk(page, 'katex', () => failing);
    await gotoApp(page, '?v=1&ch=left&lang=en&phi=40');
    await expect(page.getByRole('status').filter({ hasText: 'could not be loaded' })).toHaveText(
      'Part of the page could not be loaded; retrying.',
    );
    const panel = page.getByRole('complementary', { name: 'Chapter panel' });
    const first = panel.getByTestId('display-formula').first();
    await expect(first).toContainText('cos φ');
    await expect(first).not.toContainText('\\');
    failing = false;
    // Back online: it is tried again at once.
    await context.setOffline(true);
    await context.setOffline(false);
    await expectFormulasTypeset(panel);
    await expect(page.getByRole('status').filter({ hasText: 'could not be loaded' })).toBeHidden();
  });

  test('the 3D scene: the page says what failed, and the scene comes by itself', async ({
    page,
  }) => {
    let failing = true;
    await failChunk(page, 'SceneCanvas', () => failing);
    await page.goto('./?v=1&ch=left&lang=en');
    await expect(page.getByRole('status').filter({ hasText: 'could not be loaded' })).toHaveText(
      'Part of the page could not be loaded; retrying.',
    );
    await expect(page.getByText('could not start WebGL')).toHaveCount(0);
    failing = false;
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    await expect(page.getByRole('img', { name: /^Three arrows/ })).toBeVisible();
    await expect(page.getByRole('status').filter({ hasText: 'could not be loaded' })).toBeHidden();
  });

  test('a chapter’s 3D scene: its panel works meanwhile, and the scene comes by itself', async ({
    page,
  }) => {
    let failing = true;
    await failChunk(page, 'left-scene', () => failing);
    await page.goto('./?v=1&ch=left&lang=en');
    await expect(page.getByRole('status').filter({ hasText: 'could not be loaded' })).toHaveText(
      'Part of the page could not be loaded; retrying.',
    );
    // The panel is the chapter's own, and says no failure of its own.
    await expect(chapterTitle(page)).toContainText('Left multiplication');
    await expect(page.getByRole('alert')).toHaveCount(0);
    failing = false;
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    await expect(page.getByRole('img', { name: /^Three arrows/ })).toBeVisible();
    await expect(page.getByRole('status').filter({ hasText: 'could not be loaded' })).toBeHidden();
    await expect(page.getByRole('alert')).toHaveCount(0);
  });

  test('a part that keeps failing: a reload is offered, and it brings the same view back', async ({
    page,
  }) => {
    let failing = true;
    await failChunk(page, 'SceneCanvas', () => failing);
    await page.goto('./?v=1&ch=left&lang=en&phi=40');
    const notice = page.getByRole('status').filter({ hasText: 'could not be loaded' });
    await expect(notice).toHaveText('Part of the page could not be loaded; retrying.');
    await expect(notice.getByRole('button')).toHaveCount(0);
    // Tried at once, after 1 s and after 2 s more: then the reload is offered.
    await expect(notice).toContainText('still could not be loaded', { timeout: 10_000 });
    failing = false;
    await notice.getByRole('button', { name: 'Reload' }).click();
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    await expect(page).toHaveURL(/[?&]phi=40(&|$)/);
    await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('40');
    await expect(notice).toBeHidden();
  });

  test('a chapter: its place says so, and the chapter opens by itself once it loads', async ({
    page,
  }) => {
    let failing = true;
    await failChunk(page, 'rotation', () => failing);
    await gotoApp(page, '?v=1&ch=left&lang=en');
    await chapterNav(page).getByRole('button', { name: 'Rotation q p q⁻¹' }).click();
    await expect(page.getByRole('alert').filter({ hasText: 'could not be loaded' })).toBeVisible();
    failing = false;
    await expect(page.getByRole('heading', { level: 2 })).toContainText('Rotation');
    await expect(page.getByRole('alert').filter({ hasText: 'could not be loaded' })).toBeHidden();
  });

  test('Русский: the notice is in the page’s language', async ({ page }) => {
    await failChunk(page, 'katex', () => true);
    await gotoApp(page, '?v=1&ch=left&lang=ru');
    await expect(page.getByRole('status').filter({ hasText: 'не удалось' })).toHaveText(
      'Часть страницы не удалось загрузить; пробуем ещё раз.',
    );
  });
});
