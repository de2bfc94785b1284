import type { Page } from '@playwright/test';
import { expect, gotoApp, test } from './fixtures';

/** Waits until the service worker has precached the build and controls the page. */
async function untilControlled(page: Page): Promise<void> {
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) {
      await new Promise((resolve) =>
        navigator.serviceWorker.addEventListener('controllerchange', resolve, { once: true }),
      );
    }
  });
}

test('after the first load the explorer works with the network off, every chapter included', async ({
  page,
  context,
}) => {
  await gotoApp(page, '?v=1&ch=left');
  await untilControlled(page);
  await context.setOffline(true);
  await page.reload();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.locator('canvas')).toBeVisible();
  // A chapter never opened before still loads: its chunk was precached.
  await page.getByRole('button', { name: 'Rotation q p q⁻¹' }).click();
  await expect(page.getByRole('heading', { level: 2 })).toContainText('Rotation');
  await context.setOffline(false);
});

test('opening the worker itself as a page does not replace the offline copy of the app', async ({
  page,
  context,
}) => {
  await gotoApp(page, '?v=1&ch=left');
  await untilControlled(page);
  // Online, the worker's own file is opened as a page: a navigation (in a frame, where the
  // browser does not also ask the server's root for an icon).
  const source = await page.evaluate(
    () =>
      new Promise<string>((resolve) => {
        const frame = document.createElement('iframe');
        frame.addEventListener('load', () =>
          resolve(frame.contentDocument?.body.textContent ?? ''),
        );
        frame.src = './sw.js';
        document.body.append(frame);
      }),
  );
  expect(source).toContain('service worker');
  await context.setOffline(true);
  await gotoApp(page, '?v=1&ch=left&lang=en');
  await expect(page.getByRole('heading', { level: 2 })).toContainText('Left multiplication');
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
