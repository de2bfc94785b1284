import { expect, gotoApp, test } from './fixtures';

test('after the first load the explorer works with the network off, every chapter included', async ({
  page,
  context,
}) => {
  await gotoApp(page, '?v=1&ch=left');
  // Wait until the service worker has precached the build and controls the page.
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) {
      await new Promise((resolve) =>
        navigator.serviceWorker.addEventListener('controllerchange', resolve, { once: true }),
      );
    }
  });
  await context.setOffline(true);
  await page.reload();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.locator('canvas')).toBeVisible();
  // A chapter never opened before still loads: its chunk was precached.
  await page.getByRole('button', { name: 'Rotation q p q⁻¹' }).click();
  await expect(page.getByRole('heading', { level: 2 })).toContainText('Rotation');
  await context.setOffline(false);
});

test('a Content-Security-Policy allows only this origin', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left');
  const csp = await page
    .locator('meta[http-equiv="Content-Security-Policy"]')
    .getAttribute('content');
  expect(csp).toContain("default-src 'self'");
  expect(csp).toContain("script-src 'self'");
  expect(csp).not.toMatch(/https?:/);
});
