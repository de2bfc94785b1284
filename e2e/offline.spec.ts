import type { Page } from '@playwright/test';
import { expect, expectFormulasTypeset, gotoApp, test } from './fixtures';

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

test('inline styles are allowed only as attributes, and formulas render with no violation', async ({
  page,
}) => {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { __cspViolations: string[] }).__cspViolations = seen;
    document.addEventListener('securitypolicyviolation', (event) =>
      seen.push(`${event.violatedDirective}: ${event.blockedURI}`),
    );
  });
  await gotoApp(page, '?v=1&ch=left&lang=en');
  const csp = await page
    .locator('meta[http-equiv="Content-Security-Policy"]')
    .getAttribute('content');
  expect(csp).toContain("style-src 'self';");
  expect(csp).toContain("style-src-attr 'unsafe-inline'");
  const panel = page.getByRole('complementary', { name: 'Chapter panel' });
  await expectFormulasTypeset(panel);
  // KaTeX lays a formula out with style attributes: they apply (a blocked one would leave the
  // element's inline style empty).
  const styled = await panel.evaluate((root) => {
    const box = root.querySelector<HTMLElement>('.katex-html [style*="height"]');
    return box ? { attribute: box.style.height } : null;
  });
  expect(styled?.attribute).toBeTruthy();
  expect(
    await page.evaluate(() => (window as unknown as { __cspViolations: string[] }).__cspViolations),
  ).toEqual([]);
});

test('the service worker is registered only once the first frame is drawn', async ({ page }) => {
  // Its precache fetches and parses the whole site; before the first frame it would compete
  // with the figure for the network and the processor.
  await page.addInitScript(() => {
    const log: string[] = [];
    (window as unknown as { __order: string[] }).__order = log;
    const register = ServiceWorkerContainer.prototype.register;
    ServiceWorkerContainer.prototype.register = function (...args) {
      log.push(document.documentElement.dataset.ready === 'true' ? 'after' : 'before');
      return register.apply(this, args);
    };
  });
  await gotoApp(page, '?v=1&ch=left');
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { __order: string[] }).__order))
    .toEqual(['after']);
});
