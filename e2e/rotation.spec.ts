import type { Locator, Page } from '@playwright/test';
import { formatNumber, formatQuat } from '../src/components/format';
import {
  applyMatrix3,
  axisAngleMatrix,
  conj,
  degToRad,
  fromPolar,
  fromScalarVector,
  mul,
  normalizeVec3,
  type Quat,
  vec3,
  vectorPart,
} from '../src/quaternion';
import { expect, expectFormulasTypeset, gotoApp, settle, test } from './fixtures';
import { readQuat } from './readouts';

// A fixed state, so that the expected numbers come from the core and not from the page.
const N = normalizeVec3(vec3(-1, 1, 1));
const M = vec3(1, 2, 3);
const THETA = degToRad(60);
const STATE = '?v=1&ch=rotation&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';
const P = fromPolar(M, THETA);

/** q p q⁻¹ from the rotation matrix of the preamble: scalar part kept, vec p turned by 2φ. */
function rotated(phiDeg: number, p: Quat = P): Quat {
  return fromScalarVector(
    p.w,
    applyMatrix3(axisAngleMatrix(N, degToRad(2 * phiDeg)), vectorPart(p)),
  );
}

async function expectQuat(readout: Locator, expected: Quat, digits = 12) {
  await expect(readout.locator('dd')).toHaveText(formatQuat(expected));
  const shown = await readQuat(readout);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], digits);
}

async function expectTurn(page: Page, id: string, degrees: number) {
  const row = page.getByTestId(`turn-${id}`);
  await expect(row).toBeVisible();
  expect(Number(await row.getAttribute('data-turn'))).toBeCloseTo(degToRad(degrees), 10);
}

const phiSlider = (page: Page) => page.getByRole('slider', { name: 'Quaternion angle φ of q' });

test('moving φ from the keyboard turns vec p by 2φ about n, as the core predicts', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const slider = phiSlider(page);
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('45');
  await expectQuat(page.getByTestId('readout-qpqInv'), rotated(45));
  await expect(page.getByTestId('rotation-angles')).toHaveText(
    'quaternion angle φ = 45.0°; rotation angle 2φ = 90.0°',
  );
  await expectTurn(page, 'qpqInv', 90);
});

test('the scalar part of a general p is kept for every φ', async ({ page }) => {
  await gotoApp(page, STATE);
  const slider = phiSlider(page);
  const p0 = page.getByTestId('readout-p0');
  const r0 = page.getByTestId('readout-r0');
  await slider.focus();
  for (const key of ['PageUp', 'PageUp', 'End', 'Home', 'PageDown']) {
    await slider.press(key);
    await expect(p0.locator('dd')).toHaveText(formatNumber(Math.cos(THETA)));
    await expect(r0.locator('dd')).toHaveText(formatNumber(Math.cos(THETA)));
    const a = Number(await p0.getAttribute('data-value'));
    const b = Number(await r0.getAttribute('data-value'));
    expect(Math.abs(a - b)).toBeLessThan(1e-12);
  }
});

test('the step buttons show p q⁻¹, then q (p q⁻¹), from the keyboard', async ({ page }) => {
  await gotoApp(page, STATE);
  const q = fromPolar(N, degToRad(40));
  const pqInv = mul(P, conj(q));
  const status = page.getByTestId('rotation-step-status');
  const next = page.getByRole('button', { name: 'Next step' });
  const canvas = page.locator('canvas');
  await settle(page);
  const atOnce = await canvas.screenshot();

  await next.focus();
  await next.press('Enter');
  await expect(status).toContainText('Step 1 of 2');
  await expect(page.getByRole('button', { name: 'Step 1: p q⁻¹' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expectQuat(page.getByTestId('readout-pqInv'), pqInv);
  await expect(page.getByTestId('readout-qpqInv')).toHaveCount(0);
  await expectTurn(page, 'pqInv', 40);
  await settle(page);
  expect((await canvas.screenshot()).equals(atOnce)).toBe(false);

  await next.press('Space');
  await expect(status).toContainText('Step 2 of 2');
  await expectQuat(page.getByTestId('readout-pqInv'), pqInv);
  await expectQuat(page.getByTestId('readout-qpqInv'), mul(q, pqInv));
  await expectQuat(page.getByTestId('readout-qpqInv'), rotated(40));
  await expectTurn(page, 'qpqInv', 80);
  // At the last step "Next" stays focused and does nothing more.
  await expect(next).toBeFocused();
  await expect(next).toHaveAttribute('aria-disabled', 'true');

  const back = page.getByRole('button', { name: 'Previous step' });
  await back.focus();
  await back.press('Enter');
  await back.press('Enter');
  await expect(status).toContainText('at once');
  await expect(page.getByTestId('readout-pqInv')).toHaveCount(0);
});

test('the comparison adds q⁻¹ p (−φ) and q⁻¹ p q (−2φ)', async ({ page }) => {
  await gotoApp(page, STATE);
  const q = fromPolar(N, degToRad(40));
  const compare = page.getByRole('checkbox', { name: 'compare with q⁻¹ p and q⁻¹ p q' });
  await compare.focus();
  await compare.press('Space');
  await expect(compare).toBeChecked();
  await expectQuat(page.getByTestId('readout-qInvP'), mul(conj(q), P));
  await expectQuat(page.getByTestId('readout-qInvPq'), rotated(-40));
  await expectTurn(page, 'qInvP', -40);
  await expectTurn(page, 'qInvPq', -80);
});

test('with vec p on the axis the cone is a line, said in words, and nothing moves', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=rotation&lang=en&phi=40&n=-1,1,1&theta=60&m=-2,2,2');
  const onAxis = fromPolar(N, THETA);
  await expect(page.getByRole('note')).toContainText('the cone has shrunk to a line');
  const readout = page.getByTestId('readout-qpqInv');
  await expectQuat(readout, onAxis);
  const slider = phiSlider(page);
  await slider.focus();
  await slider.press('PageUp');
  await expect(slider).toHaveValue('76');
  await expectQuat(readout, onAxis);
  await expect(page.getByTestId('turn-qpqInv').locator('td').first()).toHaveText('—');
});

test('the chapter reads in Russian', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByRole('heading', { level: 2 })).toContainText('Поворот q p q⁻¹');
  await expect(page.getByRole('button', { name: 'Следующий шаг' })).toBeVisible();
  await expect(
    page.getByText('угол кватерниона φ = 40,0°; угол поворота 2φ = 80,0°'),
  ).toBeVisible();
});

test('the rotation chapter looks as it did (both steps and the comparison, paused)', async ({
  page,
}) => {
  await gotoApp(page, `${STATE}&cstep=2&show=compare`);
  await expectFormulasTypeset(page.getByRole('main'));
  await settle(page);
  await expect(page).toHaveScreenshot('rotation.png');
});
