import { cp, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { startServer } from '../scripts/serve-dist.mjs';
import { expect, test } from './fixtures';

const DIST = resolve(process.env.QG_DIST ?? 'dist');
const BASE = '/deployed/';

/** Waits until the page is controlled by an active service worker. */
async function controlled(page: import('@playwright/test').Page) {
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) {
      await new Promise((done) =>
        navigator.serviceWorker.addEventListener('controllerchange', done, { once: true }),
      );
    }
  });
}

const cacheNames = (page: import('@playwright/test').Page) =>
  page.evaluate(async () => (await caches.keys()).filter((key) => key.startsWith('qg-')).sort());

const deployMark = (page: import('@playwright/test').Page) =>
  page.evaluate(
    () => document.querySelector('meta[name="qg-deploy"]')?.getAttribute('content') ?? 'first',
  );

test('after a deploy the service worker takes over cleanly: a notice, the new page, only the new cache', async ({
  page,
  context,
}) => {
  // A site of our own, so that it can be redeployed under the test's feet.
  const site = await mkdtemp(join(tmpdir(), 'qg-deploy-'));
  await cp(DIST, site, { recursive: true });
  const server = await startServer({ port: 0, base: BASE, dir: site, quiet: true });
  try {
    const home = `${server.url}?v=1&ch=left&lang=en`;
    await page.goto(home);
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    await controlled(page);
    const [first] = await cacheNames(page);
    expect(first).toMatch(/^qg-[0-9a-f]{12}$/);
    expect(await deployMark(page)).toBe('first');

    // The deploy: a new page and a new worker (whose version names a new cache).
    const sw = await readFile(join(site, 'sw.js'), 'utf8');
    const version = first?.slice(3) ?? '';
    expect(sw).toContain(JSON.stringify(version));
    await writeFile(join(site, 'sw.js'), sw.replace(JSON.stringify(version), '"second0deploy"'));
    const html = await readFile(join(site, 'index.html'), 'utf8');
    await writeFile(
      join(site, 'index.html'),
      html.replace('<head>', '<head>\n    <meta name="qg-deploy" content="second" />'),
    );

    // The browser looks for a new worker on navigation, or when asked; ask.
    await page.evaluate(async () => {
      const registration = await navigator.serviceWorker.getRegistration();
      await registration?.update();
    });
    await expect(page.getByText('A new version of the explorer is ready.')).toBeVisible({
      timeout: 20_000,
    });
    // The old cache is gone once the new worker is active: nothing stale is served later.
    await expect.poll(() => cacheNames(page)).toEqual(['qg-second0deploy']);
    // The page in use kept working meanwhile.
    await expect(page.locator('canvas')).toBeVisible();

    await page.reload();
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    expect(await deployMark(page)).toBe('second');

    // Offline, the new version is what the cache serves.
    await context.setOffline(true);
    await page.reload();
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    expect(await deployMark(page)).toBe('second');
    await page.getByRole('button', { name: 'Rotation q p q⁻¹' }).click();
    await expect(page.getByRole('heading', { level: 2 })).toContainText('Rotation');
    await context.setOffline(false);
  } finally {
    await server.close();
    await rm(site, { recursive: true, force: true });
  }
});
