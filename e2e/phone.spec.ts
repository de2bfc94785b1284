import { CHAPTER_IDS } from '../src/state/store';
import { expect, gotoApp, test } from './fixtures';

test.use({
  viewport: { width: 390, height: 844 },
  hasTouch: true,
  isMobile: true,
  deviceScaleFactor: 2,
});

for (const chapter of CHAPTER_IDS) {
  test(`nothing overflows horizontally on a phone: ${chapter}`, async ({ page }) => {
    await gotoApp(page, `?v=1&ch=${chapter}`);
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
  });
}

test('the controls open in a sheet, and sliders are large enough for a finger', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=left');
  await page.getByRole('button', { name: 'Show controls' }).tap();
  await expect(page.getByRole('button', { name: 'Hide controls' })).toHaveAttribute(
    'aria-expanded',
    'true',
  );
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.scrollIntoViewIfNeeded();
  const box = await slider.boundingBox();
  expect(box?.height ?? 0).toBeGreaterThanOrEqual(40);
});
