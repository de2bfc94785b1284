import { expect, gotoApp, test } from './fixtures';

// The link (the query string) is the state: it is written at once when the page is left, when
// the fragment changes and before it is shared, and Back and Forward restore what theirs holds.
const STATE = '?v=1&ch=left&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';

/** A parameter of the link the address bar holds now. */
const linkParam = (url: string, name: string) => new URL(url).searchParams.get(name);

test('a typed φ survives a reload made at once', async ({ page }) => {
  await gotoApp(page, STATE);
  const input = page.getByRole('textbox', { name: 'φ in degrees' });
  await input.fill('-33');
  // Enter, and the page reloaded before the next animation frame: as a person cannot do it, but
  // a script, a crash or a closing phone can.
  const reloaded = page.waitForEvent('load');
  await input.evaluate((el: HTMLInputElement) => {
    el.form?.requestSubmit();
    setTimeout(() => window.location.reload(), 0);
  });
  await reloaded;
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('-33');
});

test('Back and Forward across a #fragment show the state their link holds', async ({ page }) => {
  // What Copy link hands to the clipboard, kept for the test to read.
  await page.addInitScript(() => {
    const copied: string[] = [];
    Object.defineProperty(window, '__copied', { value: copied });
    navigator.clipboard.writeText = async (text: string) => void copied.push(text);
  });
  await gotoApp(page, STATE);
  const input = page.getByRole('textbox', { name: 'φ in degrees' });
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await input.fill('60');
  await input.press('Enter');
  await expect.poll(() => linkParam(page.url(), 'phi')).toBe('60');

  await page.evaluate(() => {
    window.location.hash = 'note';
  });
  await expect(page).toHaveURL(/#note$/);
  await input.fill('80');
  await input.press('Enter');
  await expect.poll(() => linkParam(page.url(), 'phi')).toBe('80');

  await page.goBack();
  await expect(page).not.toHaveURL(/#note/);
  await expect(slider).toHaveValue('60');
  expect(linkParam(page.url(), 'phi')).toBe('60');
  await page.getByText('Share', { exact: true }).click();
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.getByText('Link copied.')).toBeVisible();
  const copied = await page.evaluate(() => (window as unknown as { __copied: string[] }).__copied);
  expect(copied.map((link) => linkParam(link, 'phi'))).toEqual(['60']);
  expect(linkParam(page.url(), 'phi')).toBe('60');

  await page.goForward();
  await expect(page).toHaveURL(/#note$/);
  await expect(slider).toHaveValue('80');
  expect(linkParam(page.url(), 'phi')).toBe('80');
});

test('opening Embed while φ plays writes the link where φ has got to', async ({ page }) => {
  await gotoApp(page, STATE);
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await page.getByRole('button', { name: 'Play φ' }).click();
  await expect(slider).not.toHaveValue('40');
  await page.getByText('Share', { exact: true }).click();
  await page.getByRole('button', { name: 'Embed…' }).click();
  await expect(page.getByRole('dialog', { name: 'Embed this figure' })).toBeVisible();
  expect(linkParam(page.url(), 'play')).toBe('phi');
  expect(linkParam(page.url(), 'phi')).not.toBe('40');
});
