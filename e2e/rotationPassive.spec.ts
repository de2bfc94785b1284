import type { Locator, Page } from '@playwright/test';
import { formatQuat } from '../src/components/format';
import {
  applyMatrix3,
  axisAngleMatrix,
  degToRad,
  fromPolar,
  fromScalarVector,
  inv,
  mul,
  normalizeVec3,
  type Quat,
  type Vec3,
  vec3,
  vectorPart,
} from '../src/quaternion';
import { expectDebugHook } from './debug-hook';
import { expect, gotoApp, settle, test } from './fixtures';
import { readQuat } from './readouts';

// A fixed state, so that the expected numbers come from the core and not from the page.
const N = normalizeVec3(vec3(-1, 1, 1));
const STATE = '?v=1&ch=rotation&lang=en&sense=passive&phi=40&n=-1,1,1&theta=60&m=1,2,3';
const P = fromPolar(vec3(1, 2, 3), degToRad(60));
const q = (phiDeg: number) => fromPolar(N, degToRad(phiDeg));

/** q⁻¹ p q from the core's product and inverse. */
const passive = (phiDeg: number): Quat => mul(mul(inv(q(phiDeg)), P), q(phiDeg));

async function expectQuat(readout: Locator, expected: Quat) {
  await expect(readout.locator('dd')).toHaveText(formatQuat(expected));
  const shown = await readQuat(readout);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], 12);
}

async function tipOf(page: Page, label: string): Promise<Vec3> {
  const point = await page.evaluate((name) => window.__qgDebug?.worldPoint(name) ?? null, label);
  if (point === null) throw new Error(`no scene object "${label}"`);
  return vec3(point.x, point.y, point.z);
}

test('passive: the readout is q⁻¹ p q, the axes turn by 2φ and p stays put', async ({ page }) => {
  await gotoApp(page, STATE);
  await expectDebugHook(page);
  // The scene's text alternative says what it now shows: the frame turning, p staying.
  const { texts } = await import('../src/chapters/rotation/texts.en');
  await expect(page.getByRole('img', { name: texts['chapter.rotation.altPassive'] })).toHaveCount(
    1,
  );
  const readout = page.getByTestId('readout-qInvPq');
  await expect(readout.locator('dt')).toHaveText('q⁻¹ p q (p in the frame turned by q)');
  await expectQuat(readout, passive(40));
  // Its vector part is vec p turned by −2φ, the preamble's matrix.
  const back = applyMatrix3(axisAngleMatrix(N, degToRad(-80)), vectorPart(P));
  const shown = await readQuat(readout);
  expect(shown.x).toBeCloseTo(back.x, 12);
  expect(shown.y).toBeCloseTo(back.y, 12);
  expect(shown.z).toBeCloseTo(back.z, 12);
  await expect(page.getByTestId('readout-qpqInv')).toHaveCount(0);
  await expect(page.getByTestId('rotation-passive-note')).toContainText('−2φ');
  await expect(page.getByTestId('rotation-steps-passive')).toBeVisible();

  // x′, y′, z′ are the world axes turned by 2φ about n; p's arrow is vec p.
  const turn = axisAngleMatrix(N, degToRad(80));
  const axes = { 'x′': vec3(1, 0, 0), 'y′': vec3(0, 1, 0), 'z′': vec3(0, 0, 1) };
  for (const [label, e] of Object.entries(axes)) {
    const tip = await tipOf(page, `tip ${label}`);
    const expected = applyMatrix3(turn, e);
    for (const key of ['x', 'y', 'z'] as const) expect(tip[key]).toBeCloseTo(expected[key], 5);
  }
  const p = await tipOf(page, 'tip p');
  for (const key of ['x', 'y', 'z'] as const) expect(p[key]).toBeCloseTo(vectorPart(P)[key], 5);

  // Moving φ turns the frame and the readout, and leaves p where it was.
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('45');
  await expectQuat(readout, passive(45));
  await settle(page);
  const x = await tipOf(page, 'tip x′');
  const expected = applyMatrix3(axisAngleMatrix(N, degToRad(90)), vec3(1, 0, 0));
  for (const key of ['x', 'y', 'z'] as const) expect(x[key]).toBeCloseTo(expected[key], 5);
  const still = await tipOf(page, 'tip p');
  for (const key of ['x', 'y', 'z'] as const) expect(still[key]).toBeCloseTo(vectorPart(P)[key], 5);
});

test('passive under JPL: the same numbers, named q ⊗ p ⊗ q⁻¹', async ({ page }) => {
  await gotoApp(page, `${STATE}&product=jpl`);
  const readout = page.getByTestId('readout-qInvPq');
  await expect(readout.locator('dt')).toHaveText('q ⊗ p ⊗ q⁻¹ (p in the frame turned by q)');
  const shown = await readQuat(readout);
  const expected = passive(40);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], 12);
  await expect(page.getByTestId('turn-qInvPq').locator('th')).toContainText('q ⊗ p ⊗ q⁻¹');
});

test('active under JPL: q p q⁻¹ is named q⁻¹ ⊗ p ⊗ q', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=rotation&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3&product=jpl');
  const readout = page.getByTestId('readout-qpqInv');
  await expect(readout.locator('dt')).toHaveText('q⁻¹ ⊗ p ⊗ q');
  const shown = await readQuat(readout);
  const expected = fromScalarVector(
    P.w,
    applyMatrix3(axisAngleMatrix(N, degToRad(80)), vectorPart(P)),
  );
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], 12);
});
