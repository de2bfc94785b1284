import { expect, gotoApp, test } from './fixtures';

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
  // It draws again: the picture is back, and it still follows the sliders.
  await expect
    .poll(async () => (await canvas.screenshot()).equals(before), { timeout: 15_000 })
    .toBe(true);
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  await slider.press('PageUp');
  await expect.poll(async () => (await canvas.screenshot()).equals(before)).toBe(false);
});

test.describe('without WebGL', () => {
  test.use({ allowedConsoleErrors: [/WebGL|THREE|context/i] });

  test('the page still teaches: a message, the controls, the numbers and the formulas', async ({
    page,
  }) => {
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
    await gotoApp(page, '?v=1&ch=left&lang=en');
    await expect(
      page.getByRole('alert').filter({ hasText: 'could not start WebGL' }),
    ).toBeVisible();
    const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
    await slider.focus();
    await slider.press('ArrowRight');
    await expect(slider).toHaveValue('41');
    await expect(page.getByTestId('readout-qp').locator('dd')).not.toContainText('NaN');
  });
});
