/**
 * Honest numbers (issue 16, items 8–10 and the small defects of typed input, lectures, speed,
 * shortcuts and the canvas's fallback): each test drives the built page as a person does.
 */
import { expect, gotoApp, test } from './fixtures';

const LEFT = '?v=1&ch=left&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';

/** The link as the page has written it (at most four times a second, so polled). */
const linkParam = (page: import('@playwright/test').Page, name: string) =>
  page.evaluate((n) => new URL(window.location.href).searchParams.get(n), name);

test.describe('huge angles are reduced exactly', () => {
  test('1e20 typed into the φ box is −80°, in the slider and the link', async ({ page }) => {
    await gotoApp(page, LEFT);
    const box = page.getByRole('textbox', { name: 'φ in degrees' });
    await box.fill('1e20');
    await box.press('Enter');
    await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('-80');
    await expect(box).toHaveValue('-80.0');
    await expect.poll(() => linkParam(page, 'phi')).toBe('-80');
  });

  test('360e12 and 1e300 in a link open at 0° and −80°', async ({ page }) => {
    await gotoApp(page, '?v=1&ch=left&lang=en&phi=360e12&theta=1e300');
    await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('0');
    await expect(page.getByRole('alert')).toHaveCount(0);
    await expect.poll(() => linkParam(page, 'phi')).toBe('0');
    await expect.poll(() => linkParam(page, 'theta')).toBe('-80');
  });
});

test('a half turn is 180, never −180: ← ten times from −170 shows and writes 180', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=left&lang=en&phi=-170&n=0,0,1&theta=60&m=1,2,3');
  // Ten steps of −1° land a hair above −π (rounding), which once read −180.0 and wrote phi=-180.
  for (let i = 0; i < 10; i += 1) await page.keyboard.press('ArrowLeft');
  await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('180');
  await expect(page.getByRole('textbox', { name: 'φ in degrees' })).toHaveValue('180.0');
  await expect.poll(() => linkParam(page, 'phi')).toBe('180');
});

test.describe('an angle of a zero (w, z) part is undefined', () => {
  const ISSUE = 'phi=70&n=1,1,1&theta=90&m=-1,1,0';
  test('Special frames and Rotation say so, in English and in Russian', async ({ page }) => {
    await gotoApp(page, `?v=1&ch=frames&lang=en&${ISSUE}`);
    await expect(page.getByTestId('zero-part-note')).toHaveText(
      'p′: angle undefined (the (w, z) part is 0), so its polar form is written 0.',
    );
    await gotoApp(page, `?v=1&ch=rotation&lang=ru&${ISSUE}`);
    await expect(page.getByTestId('zero-part-note')).toHaveText(
      'p: угол не определён (часть (w, z) равна 0), поэтому её полярная форма записана как 0.',
    );
  });
});

test.describe('typed boxes', () => {
  test('a refused "abc" and its message give way when the slider moves', async ({ page }) => {
    await gotoApp(page, LEFT);
    const box = page.getByRole('textbox', { name: 'φ in degrees' });
    await box.fill('abc');
    await box.press('Enter');
    await expect(page.getByRole('alert')).toContainText('“abc” is not a number');
    const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
    await slider.focus();
    await slider.press('ArrowRight');
    await expect(slider).toHaveValue('41');
    await expect(box).toHaveValue('41.0');
    await expect(page.getByRole('alert')).toHaveCount(0);
  });

  test('a refused value’s message switches language with the page', async ({ page }) => {
    await gotoApp(page, LEFT);
    const box = page.getByRole('textbox', { name: 'φ in degrees' });
    await box.fill('abc');
    await box.press('Enter');
    await expect(page.getByRole('alert')).toContainText('is not a number');
    await page.getByRole('button', { name: 'Русский' }).click();
    await expect(page.getByRole('alert')).toContainText('«abc» — не число');
  });

  test('a typed axis is applied on Tab, and the box follows the sliders after', async ({
    page,
  }) => {
    await gotoApp(page, LEFT);
    const box = page.getByRole('textbox', { name: 'Axis of q as x y z' });
    await box.fill('0 0 5');
    await box.press('Tab');
    await expect.poll(() => linkParam(page, 'n')).toBe('0,0,1');
    await expect(box).toHaveValue('0.000 0.000 1.000');
    const azimuth = page.getByRole('slider', { name: 'Azimuth of the axis of q' });
    await azimuth.focus();
    await azimuth.press('ArrowRight');
    await page.getByRole('slider', { name: 'Elevation of the axis of q' }).press('PageDown');
    await expect(box).not.toHaveValue('0.000 0.000 1.000');
    await expect.poll(() => linkParam(page, 'n')).not.toBe('0,0,1');
  });

  test('a flood of 2000 slider inputs in one task is followed to the last one', async ({
    page,
  }) => {
    // Each input of a controlled slider is committed at once. The typed box beside it must not
    // answer every commit with an update of its own: React stops a page after 50 nested ones.
    await gotoApp(page, LEFT);
    await page.evaluate(() => {
      const slider = document.querySelector<HTMLInputElement>('input[type="range"]');
      const setValue = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, 'value')?.set;
      if (!slider || !setValue) throw new Error('no slider');
      for (let i = 0; i < 2000; i++) {
        setValue.call(slider, String((i % 360) - 180));
        slider.dispatchEvent(new Event('input', { bubbles: true }));
      }
    });
    // The last input was (1999 mod 360) − 180 = 19.
    await expect(page.getByRole('textbox', { name: 'φ in degrees' })).toHaveValue('19.0');
    await expect.poll(() => linkParam(page, 'phi')).toBe('19');
  });

  test('z1=0,45 keeps its angle: the link and the angle slider say 45', async ({ page }) => {
    await gotoApp(page, '?v=1&ch=complex&lang=en&z1=0,45&z2=1,30');
    await expect(page.getByRole('slider', { name: 'Angle φ of z₁, degrees' })).toHaveValue('45');
    await expect.poll(() => linkParam(page, 'z1')).toBe('0,45');
  });
});

test('a lecture of 21 states is refused naming the limit of a lecture', async ({ page }) => {
  const states = Array.from({ length: 21 }, (_, i) => `phi=${i}`).join('|');
  await gotoApp(page, `?v=1&ch=left&lang=en&seq=${encodeURIComponent(states)}`);
  await expect(page.getByRole('status').filter({ hasText: 'Ignored from the link' })).toContainText(
    'seq (a lecture holds at most 20 states, and this one has 21)',
  );
});

test('speed=360 shows its slider at 360, and one ArrowLeft gives 359', async ({ page }) => {
  await gotoApp(page, `${LEFT}&speed=360`);
  const speed = page.getByRole('slider', { name: 'Speed, degrees per second' });
  await expect(speed).toHaveValue('360');
  await speed.focus();
  await speed.press('ArrowLeft');
  await expect(speed).toHaveValue('359');
  await expect.poll(() => linkParam(page, 'speed')).toBe('359');
});

test('with the shortcut list open, ] and r do nothing', async ({ page }) => {
  await gotoApp(page, LEFT);
  await page.locator('body').press('?');
  const dialog = page.getByRole('dialog', { name: 'How to use the page' });
  await expect(dialog).toBeVisible();
  await page.keyboard.press(']');
  await page.keyboard.press('r');
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  await expect.poll(() => linkParam(page, 'ch')).toBe('left');
  await expect.poll(() => linkParam(page, 'phi')).toBe('40');
  // With the dialog closed the shortcuts work again.
  await page.locator('body').press(']');
  await expect.poll(() => linkParam(page, 'ch')).not.toBe('left');
});

test('a working canvas holds no alert that WebGL could not start', async ({ page }) => {
  await gotoApp(page, LEFT);
  const canvas = page.locator('canvas');
  await expect(canvas).toBeVisible();
  // The fallback content stays for a browser without canvas, but is no live alert.
  await expect(canvas.getByText('could not start WebGL')).toHaveCount(1);
  await expect(canvas.locator('[role="alert"]')).toHaveCount(0);
  await expect(page.getByRole('alert')).toHaveCount(0);
});
