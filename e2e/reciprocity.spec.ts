import type { Locator, Page } from '@playwright/test';
import { formatNumber, formatQuat } from '../src/components/format';
import {
  degToRad,
  distanceToAxis,
  fromPolar,
  mul,
  normalizeVec3,
  vec3,
  vectorPart,
} from '../src/quaternion';
import { expect, gotoApp, settle, test } from './fixtures';
import { readQuat } from './readouts';

// A fixed state, so that the expected numbers come from the core and not from the page.
const N = vec3(-1, 1, 1);
const M = vec3(1, 2, 3);
const STATE = '?v=1&ch=reciprocity&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';
const PHI_SLIDER = { name: 'Quaternion angle φ of q' } as const;
const THETA_SLIDER = { name: 'Quaternion angle θ of p' } as const;

async function radiansOf(slider: Locator): Promise<number> {
  return degToRad(Number(await slider.inputValue()));
}

/** Checks the four numbers of the invariant against the core, for the sliders' angles. */
async function expectOnBothCylinders(page: Page, phi: number, theta: number) {
  // |vec p⊥n| and |vec q⊥m| from the core, for these angles.
  const radiusN = distanceToAxis(vectorPart(fromPolar(M, theta)), normalizeVec3(N));
  const radiusM = distanceToAxis(vectorPart(fromPolar(N, phi)), normalizeVec3(M));
  for (const [id, value] of [
    ['radius-n', radiusN],
    ['distance-n', radiusN],
    ['radius-m', radiusM],
    ['distance-m', radiusM],
  ] as const) {
    await expect(page.getByTestId(`readout-${id}`).locator('dd')).toHaveText(formatNumber(value));
  }
  for (const axis of ['n', 'm']) {
    const r = Number(await page.getByTestId(`readout-radius-${axis}`).getAttribute('data-value'));
    const d = Number(await page.getByTestId(`readout-distance-${axis}`).getAttribute('data-value'));
    expect(Math.abs(r - d), axis).toBeLessThan(1e-12);
  }
}

test('the product is on both cylinders at every φ and θ set from the keyboard', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const phi = page.getByRole('slider', PHI_SLIDER);
  const theta = page.getByRole('slider', THETA_SLIDER);
  const steps: readonly [Locator, string][] = [
    [phi, 'PageUp'],
    [theta, 'PageDown'],
    [theta, 'PageDown'],
    [phi, 'End'],
    [theta, 'ArrowRight'],
    [phi, 'Home'],
  ];
  for (const [slider, key] of steps) {
    await slider.focus();
    await slider.press(key);
    await expectOnBothCylinders(page, await radiansOf(phi), await radiansOf(theta));
  }
});

test('moving both angles sets qp to the product the core predicts', async ({ page }) => {
  await gotoApp(page, STATE);
  const phi = page.getByRole('slider', PHI_SLIDER);
  const theta = page.getByRole('slider', THETA_SLIDER);
  await phi.focus();
  for (let i = 0; i < 15; i++) await phi.press('ArrowRight');
  await theta.focus();
  for (let i = 0; i < 3; i++) await theta.press('ArrowLeft');
  await expect(phi).toHaveValue('55');
  await expect(theta).toHaveValue('57');
  const expected = mul(fromPolar(N, degToRad(55)), fromPolar(M, degToRad(57)));
  const readout = page.getByTestId('readout-qp');
  await expect(readout.locator('dd')).toHaveText(formatQuat(expected));
  const shown = await readQuat(readout);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], 12);
  // Both readings (6.19) and (6.20) end with the same vec(qp).
  const formulas = page.getByTestId('reciprocity-formulas');
  for (const c of [expected.x, expected.y, expected.z])
    await expect(formulas).toContainText(formatNumber(c, 3));
});

test('each object can be hidden: both cylinders, the unit sphere and the arcs', async ({
  page,
}) => {
  test.slow(); // eight screenshots of a software-rendered canvas
  await gotoApp(page, STATE);
  const canvas = page.locator('canvas');
  for (const name of [
    'cylinder about n',
    'cylinder about m',
    'unit sphere',
    'spherical triangle',
  ]) {
    await settle(page);
    const before = await canvas.screenshot();
    const box = page.getByRole('checkbox', { name });
    await box.uncheck();
    await expect(box).not.toBeChecked();
    await settle(page);
    expect((await canvas.screenshot()).equals(before), name).toBe(false);
  }
});

test('with q = 1 the arcs to q are left out, and the page says why', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('combobox', { name: 'Presets' }).selectOption('qOne');
  const notes = page.getByRole('note');
  await expect(notes.filter({ hasText: '(q = ±1): it has no direction' })).toHaveCount(1);
  await expect(notes.filter({ hasText: 'blue cylinder about m has radius 0' })).toHaveCount(1);
  await expect(page.getByTestId('readout-sides')).toContainText('q–p no arc');
  await expect(page.getByTestId('readout-sides')).toContainText('qp–q no arc');
  await expectOnBothCylinders(page, 0, degToRad(60));
});

test('φ and θ play together, and the product stays on both cylinders', async ({ page }) => {
  test.slow(); // playback with software WebGL on a busy machine
  await gotoApp(page, STATE);
  const phi = page.getByRole('slider', PHI_SLIDER);
  const theta = page.getByRole('slider', THETA_SLIDER);
  await page.getByRole('button', { name: 'Play φ' }).click();
  await page.getByRole('button', { name: 'Play θ' }).click();
  await expect(phi).not.toHaveValue('40', { timeout: 10_000 });
  await expect(theta).not.toHaveValue('60', { timeout: 10_000 });
  await page.getByRole('button', { name: 'Pause φ' }).click();
  await page.getByRole('button', { name: 'Pause θ' }).click();
  await expect(page.getByRole('button', { name: 'Play θ' })).toBeVisible();
  for (const axis of ['n', 'm']) {
    const radius = page.getByTestId(`readout-radius-${axis}`);
    const distance = page.getByTestId(`readout-distance-${axis}`);
    await expect(distance.locator('dd')).toHaveText(
      (await radius.locator('dd').textContent()) ?? '',
    );
    const r = Number(await radius.getAttribute('data-value'));
    const d = Number(await distance.getAttribute('data-value'));
    expect(Math.abs(r - d), axis).toBeLessThan(1e-12);
  }
});

test('predict, then reveal: the answer appears only when asked for', async ({ page }) => {
  await gotoApp(page, STATE);
  await expect(page.getByText('It swells and shrinks')).toHaveCount(0);
  await page.getByRole('button', { name: 'Show the answer' }).click();
  await expect(page.getByText('It swells and shrinks')).toBeVisible();
});

test('the chapter reads in Russian after switching language', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByRole('heading', { level: 2 })).toContainText('Взаимность');
  await expect(page.getByRole('checkbox', { name: 'сферический треугольник' })).toBeVisible();
  await expect(page.getByRole('checkbox', { name: 'единичная сфера' })).toBeVisible();
});

test('looks as it did: both cylinders, the sphere and the triangle at rest', async ({ page }) => {
  await gotoApp(page, STATE);
  await settle(page);
  await expect(page.locator('canvas')).toHaveScreenshot('reciprocity.png');
});
