import type { Locator } from '@playwright/test';
import { formatNumber, formatQuat } from '../src/components/format';
import {
  degToRad,
  distanceToAxis,
  fromPolar,
  mul,
  normalizeVec3,
  vec3,
  vectorPart,
  wrapAngle,
} from '../src/quaternion';
import { expect, gotoApp, settle, test } from './fixtures';
import { readQuat } from './readouts';

// A fixed state, so that the expected numbers come from the core and not from the page.
const N = vec3(-1, 1, 1);
const M = vec3(1, 2, 3);
const PHI = degToRad(40);
const STATE = '?v=1&ch=right&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';
const THETA_SLIDER = { name: 'Quaternion angle θ of p' } as const;

/** The slider's value in radians. */
async function thetaOf(slider: Locator): Promise<number> {
  return degToRad(Number(await slider.inputValue()));
}

/** |vec q⊥m|, from the core: it depends on q and m only, never on θ. */
const RADIUS = distanceToAxis(vectorPart(fromPolar(N, PHI)), normalizeVec3(M));

test('moving θ from the keyboard sets qp to the product the core predicts', async ({ page }) => {
  await gotoApp(page, STATE);
  const slider = page.getByRole('slider', THETA_SLIDER);
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('65');

  const expected = mul(fromPolar(N, PHI), fromPolar(M, degToRad(65)));
  const readout = page.getByTestId('readout-qp');
  await expect(readout.locator('dd')).toHaveText(formatQuat(expected));
  const shown = await readQuat(readout);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], 12);
});

test('the distance of qp from m stays equal to the radius |vec q⊥m|, and qp turns by −θ', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const slider = page.getByRole('slider', THETA_SLIDER);
  const radius = page.getByTestId('readout-radius');
  const distance = page.getByTestId('readout-distance');
  const turn = page.getByTestId('readout-turn');
  await slider.focus();
  for (const key of ['PageUp', 'PageUp', 'End', 'Home', 'PageDown', 'ArrowLeft']) {
    await slider.press(key);
    await expect(radius.locator('dd')).toHaveText(formatNumber(RADIUS));
    await expect(distance.locator('dd')).toHaveText(formatNumber(RADIUS));
    const r = Number(await radius.getAttribute('data-value'));
    const d = Number(await distance.getAttribute('data-value'));
    expect(Math.abs(r - d)).toBeLessThan(1e-12);
    // The opposite sense to the left action: vec q⊥m turned by −θ about m.
    const theta = await thetaOf(slider);
    const measured = Number(await turn.getAttribute('data-value'));
    expect(Math.abs(wrapAngle(measured + theta))).toBeLessThan(1e-9);
  }
});

test('moving θ changes the picture', async ({ page }) => {
  await gotoApp(page, STATE);
  const canvas = page.locator('canvas');
  await settle(page);
  const before = await canvas.screenshot();
  const slider = page.getByRole('slider', THETA_SLIDER);
  await slider.focus();
  await slider.press('PageUp');
  await settle(page);
  expect((await canvas.screenshot()).equals(before)).toBe(false);
});

test('each object can be hidden: the cylinder about m, the trace and the whole ellipse', async ({
  page,
}) => {
  test.slow(); // six screenshots of a software-rendered canvas
  await gotoApp(page, STATE);
  // Leave a trace first, so that hiding it has something to hide.
  const slider = page.getByRole('slider', THETA_SLIDER);
  await slider.focus();
  await slider.press('PageUp');
  await slider.press('PageUp');
  const canvas = page.locator('canvas');
  for (const name of ['cylinder about m', 'trace of qp', 'whole ellipse']) {
    await settle(page);
    const before = await canvas.screenshot();
    const box = page.getByRole('checkbox', { name });
    await box.uncheck();
    await expect(box).not.toBeChecked();
    await settle(page);
    expect((await canvas.screenshot()).equals(before), name).toBe(false);
  }
});

test('playing θ moves qp round the cylinder, and it never leaves it', async ({ page }) => {
  test.slow(); // playback with software WebGL on a busy machine
  await gotoApp(page, STATE);
  const slider = page.getByRole('slider', THETA_SLIDER);
  await page.getByRole('button', { name: 'Play θ' }).click();
  await expect(slider).not.toHaveValue('60', { timeout: 10_000 });
  await page.getByRole('button', { name: 'Pause θ' }).click();
  await expect(page.getByRole('button', { name: 'Play θ' })).toBeVisible();
  const theta = await thetaOf(slider);
  await expect(page.getByTestId('readout-distance').locator('dd')).toHaveText(formatNumber(RADIUS));
  // The formulas catch up once playing stops: (6.20) ends with vec(qp), to 3 decimals.
  const qp = await readQuat(page.getByTestId('readout-qp'));
  const formulas = page.getByTestId('right-formulas');
  for (const c of [qp.x, qp.y, qp.z]) await expect(formulas).toContainText(formatNumber(c, 3));
  // The slider shows whole degrees; the product is that of the angle the store holds.
  const expected = mul(fromPolar(N, PHI), fromPolar(M, theta));
  expect(Math.abs(qp.w - expected.w)).toBeLessThan(0.01);
});

test('q = 1 shrinks the cylinder to its axis line, and the page says so', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('combobox', { name: 'Presets' }).selectOption('qOne');
  await expect(page.getByRole('note')).toContainText('q = ±1, so');
  await expect(page.getByTestId('readout-radius').locator('dd')).toHaveText('0.0000');
  await expect(page.getByTestId('readout-turn').locator('dd')).toContainText(
    ': no direction to turn',
  );
});

test('parallel axes shrink the cylinder too, with their own sentence', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('combobox', { name: 'Presets' }).selectOption('parallel');
  await expect(page.getByRole('note')).toContainText('lies along the axis m of p, so the cylinder');
  await expect(page.getByTestId('readout-distance').locator('dd')).toHaveText('0.0000');
});

test('predict, then reveal: the answer appears only when asked for', async ({ page }) => {
  await gotoApp(page, STATE);
  await expect(page.getByText('No, the other way')).toHaveCount(0);
  await page.getByRole('button', { name: 'Show the answer' }).click();
  await expect(page.getByText('No, the other way')).toBeVisible();
});

test('the formulas cite (6.20)–(6.23) and follow θ', async ({ page }) => {
  await gotoApp(page, STATE);
  const formulas = page.getByTestId('right-formulas');
  for (const eq of ['(6.20)', '(6.21)', '(6.22)', '(6.23)'])
    await expect(formulas.getByText(eq, { exact: true })).toBeVisible();
  const slider = page.getByRole('slider', THETA_SLIDER);
  await slider.focus();
  for (let i = 0; i < 10; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('70');
  const expected = mul(fromPolar(N, PHI), fromPolar(M, degToRad(70)));
  // The scalar part is the same in every frame; (6.23) ends with the product in p's frame.
  await expect(formulas).toContainText(formatNumber(expected.w));
  // The turn of vec q⊥m about m is −θ (KaTeX writes the degree sign as a raised ∘).
  await expect(formulas).toContainText(formatNumber(-70, 1));
});

test('the chapter reads in Russian after switching language', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByRole('heading', { level: 2 })).toContainText('Умножение справа');
  await expect(page.getByRole('slider', { name: 'Угол θ кватерниона p' })).toBeVisible();
  await expect(page.getByRole('checkbox', { name: 'цилиндр вокруг m' })).toBeVisible();
});

test('looks as it did: the right-multiplication scene at rest', async ({ page }) => {
  await gotoApp(page, STATE);
  const slider = page.getByRole('slider', THETA_SLIDER);
  await slider.focus();
  for (const key of ['PageUp', 'PageUp', 'PageUp']) await slider.press(key);
  await slider.blur();
  await settle(page);
  await expect(page.locator('canvas')).toHaveScreenshot('right.png');
});
