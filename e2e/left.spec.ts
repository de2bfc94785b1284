import { formatNumber, formatQuat } from '../src/components/format';
import { degToRad, fromPolar, mul, normalizeVec3, vec3 } from '../src/quaternion';
import { expect, gotoApp, settle, test } from './fixtures';
import { readQuat } from './readouts';

// A fixed state, so that the expected numbers come from the core and not from the page.
const N = vec3(-1, 1, 1);
const M = vec3(1, 2, 3);
const STATE = '?v=1&ch=left&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';

test('moving φ from the keyboard sets qp to the product the core predicts', async ({ page }) => {
  await gotoApp(page, STATE);
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('45');

  const expected = mul(fromPolar(N, degToRad(45)), fromPolar(M, degToRad(60)));
  const readout = page.getByTestId('readout-qp');
  await expect(readout.locator('dd')).toHaveText(formatQuat(expected));
  const shown = await readQuat(readout);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], 12);
});

test('moving φ changes the picture', async ({ page }) => {
  await gotoApp(page, STATE);
  const canvas = page.locator('canvas');
  await settle(page);
  const before = await canvas.screenshot();
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  await slider.press('PageUp');
  await settle(page);
  const after = await canvas.screenshot();
  expect(after.equals(before)).toBe(false);
});

test('the distance of qp from the axis stays equal to the cylinder radius as φ moves', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  const radius = page.getByTestId('readout-radius');
  const distance = page.getByTestId('readout-distance');
  // |vec p⊥n| computed here from the definition, not read from the page.
  const n = normalizeVec3(N);
  const m = normalizeVec3(M);
  const s = Math.sin(degToRad(60));
  const vp = vec3(m.x * s, m.y * s, m.z * s);
  const along = vp.x * n.x + vp.y * n.y + vp.z * n.z;
  const expectedRadius = Math.hypot(vp.x - along * n.x, vp.y - along * n.y, vp.z - along * n.z);
  await slider.focus();
  for (const key of ['PageUp', 'PageUp', 'End', 'Home', 'PageDown']) {
    await slider.press(key);
    await expect(radius.locator('dd')).toHaveText(formatNumber(expectedRadius));
    await expect(distance.locator('dd')).toHaveText(formatNumber(expectedRadius));
    const r = Number(await radius.getAttribute('data-value'));
    const d = Number(await distance.getAttribute('data-value'));
    expect(Math.abs(r - d)).toBeLessThan(1e-12);
  }
});

test('a typed zero axis is refused with a message and changes nothing', async ({ page }) => {
  await gotoApp(page, STATE);
  const before = await page.getByTestId('readout-qp').getAttribute('data-quat');
  const axis = page.getByRole('textbox', { name: 'Axis of q as x y z' });
  await axis.fill('0 0 0');
  await axis.press('Enter');
  await expect(page.getByRole('alert')).toContainText('has no direction');
  await expect(page.getByTestId('readout-qp')).toHaveAttribute('data-quat', before ?? '');
});

test('a typed angle that is not a number is refused with a message', async ({ page }) => {
  await gotoApp(page, STATE);
  const input = page.getByRole('textbox', { name: 'φ in degrees' });
  await input.fill('abc');
  await input.press('Enter');
  await expect(page.getByRole('alert')).toContainText('“abc” is not a number');
  await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('40');
});

test('the page is fully in Russian after switching language', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'ru');
  await expect(page.getByRole('heading', { level: 1 })).toHaveText('Геометрия кватернионов');
  await expect(page.getByRole('slider', { name: 'Угол φ кватерниона q' })).toBeVisible();
});
