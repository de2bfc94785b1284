import { expect, test } from './fixtures';

const STATE = 'v=1&ch=left&lang=en&phi=40&n=0,0,1&theta=90&m=1,0,0';

// The host page is served by a route; a service worker of the app (same origin) would take the
// navigation itself, past the route. Offline behaviour has its own test (offline.spec.ts).
test.use({ serviceWorkers: 'block' });

/** A slide-like host page, taller than the window, with the explorer in an iframe. */
function hostPage(src: string): string {
  return `<!doctype html><html><head><link rel="icon" href="data:,"></head><body style="margin:0">
    <h1>Lecture 3</h1>
    <iframe id="figure" src="${src}" width="800" height="450" style="border:0" title="Quaternion Geometry"></iframe>
    <div style="height:3000px">more slides</div></body></html>`;
}

test('the embed dialog builds a snippet that shows just the figure, locked, in a host page', async ({
  page,
  baseURL,
}) => {
  await page.goto(`${baseURL}?${STATE}`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await page.getByText('Share').click();
  await page.getByRole('button', { name: 'Embed…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Embed this figure' });
  await dialog.getByLabel('Lock the parameters').check();
  const snippet = await dialog
    .getByRole('textbox', { name: 'HTML to paste into a slide or a page' })
    .inputValue();
  expect(snippet).toMatch(/^<iframe src="[^"]+embed=1/);
  expect(snippet).toContain('lock=1');
  const src = (snippet.match(/src="([^"]+)"/)?.[1] ?? '').replace(/&amp;/g, '&');

  // The host page is served from the same test server's origin so no third-party request is made.
  await page.route(`${baseURL}host.html`, (route) =>
    route.fulfill({ contentType: 'text/html', body: hostPage(src) }),
  );
  await page.goto(`${baseURL}host.html`);
  const frame = page.frameLocator('#figure');
  await expect(frame.locator('html')).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  await expect(frame.locator('canvas')).toBeVisible();
  await expect(frame.getByRole('navigation')).toHaveCount(0);
  await expect(frame.getByRole('slider', { name: 'Quaternion angle φ of q' })).toBeDisabled();

  // The wheel over the figure scrolls the slide, not the figure.
  await page.mouse.move(400, 300);
  await page.mouse.wheel(0, 600);
  await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(100);
});

test('an embed without controls shows only the figure', async ({ page, baseURL }) => {
  await page.goto(`${baseURL}?${STATE}&embed=1&controls=0`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.locator('canvas')).toBeVisible();
  await expect(page.getByRole('slider')).toHaveCount(0);
  const box = await page.locator('canvas').boundingBox();
  const size = page.viewportSize();
  expect(box?.width).toBeGreaterThan((size?.width ?? 0) * 0.95);
});
