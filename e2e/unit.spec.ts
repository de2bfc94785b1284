import type { Locator } from '@playwright/test';
import { formatNumber, formatQuat } from '../src/components/format';
import {
  applyMatrix3,
  axisAngleMatrix,
  degToRad,
  fromPolar,
  fromScalarVector,
  mul,
  neg,
  normalizeVec3,
  type Quat,
  vec3,
  vectorPart,
} from '../src/quaternion';
import { expect, gotoApp, settle, test } from './fixtures';
import { readQuat } from './readouts';

// A fixed state, so that the expected numbers come from the core and not from the page.
const N = normalizeVec3(vec3(-1, 1, 1));
const M = vec3(1, 2, 3);
const P = fromPolar(M, degToRad(60));
const STATE = '?v=1&ch=unit&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';

async function expectQuat(readout: Locator, expected: Quat, digits = 12) {
  await expect(readout.locator('dd')).toHaveText(formatQuat(expected));
  const shown = await readQuat(readout);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], digits);
}

/** q p q⁻¹ from the rotation matrix of the preamble. */
function rotated(phiDeg: number): Quat {
  return fromScalarVector(
    P.w,
    applyMatrix3(axisAngleMatrix(N, degToRad(2 * phiDeg)), vectorPart(P)),
  );
}

test('moving φ from the keyboard moves q in the ball, with q₀ = +√(1 − |vec q|²)', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('45');
  const q = fromPolar(N, degToRad(45));
  await expectQuat(page.getByTestId('readout-q'), q);
  const radius = Math.hypot(q.x, q.y, q.z);
  await expect(page.getByTestId('readout-radius').locator('dd')).toHaveText(formatNumber(radius));
  const q0 = Math.sqrt(1 - radius * radius);
  await expect(page.getByTestId('readout-q0').locator('dd')).toHaveText(`+${formatNumber(q0)}`);
  expect(Number(await page.getByTestId('readout-q0').getAttribute('data-value'))).toBeCloseTo(
    q.w,
    12,
  );
  await expect(page.getByTestId('readout-axis').locator('dd')).toHaveText(
    `(${formatNumber(N.x)}, ${formatNumber(N.y)}, ${formatNumber(N.z)})`,
  );
  await expect(page.getByTestId('figure-q0')).toContainText(`= +${formatNumber(q0)}`);
});

test('−q gives the same rotated vector and the negated product', async ({ page }) => {
  await gotoApp(page, STATE);
  const q = fromPolar(N, degToRad(40));
  const show = page.getByRole('button', { name: 'Show −q beside q' });
  await show.focus();
  await show.press('Enter');
  await expect(show).toHaveAttribute('aria-pressed', 'true');
  await expectQuat(page.getByTestId('readout-negQ'), neg(q));
  await expectQuat(page.getByTestId('readout-conj'), rotated(40));
  await expectQuat(page.getByTestId('readout-negConj'), rotated(40));
  expect(
    Number(await page.getByTestId('readout-conjDifference').getAttribute('data-value')),
  ).toBeLessThan(1e-12);
  const qp = mul(q, P);
  await expectQuat(page.getByTestId('readout-qp'), qp);
  await expectQuat(page.getByTestId('readout-negQp'), neg(qp));
  expect(
    Number(await page.getByTestId('readout-productSum').getAttribute('data-value')),
  ).toBeLessThan(1e-15);
});

test('adding 180° to φ turns q into −q and leaves q p q⁻¹ where it was', async ({ page }) => {
  await gotoApp(page, STATE);
  const q = fromPolar(N, degToRad(40));
  const before = await readQuat(page.getByTestId('readout-conj'));
  const add = page.getByRole('button', { name: 'Add 180° to φ' });
  await add.focus();
  await add.press('Enter');
  await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('-140');
  await expectQuat(page.getByTestId('readout-q'), neg(q));
  await expect(page.getByTestId('readout-q0').locator('dd')).toHaveText(
    `\u2212${formatNumber(Math.cos(degToRad(40)))}`,
  );
  const after = await readQuat(page.getByTestId('readout-conj'));
  for (const key of ['w', 'x', 'y', 'z'] as const) expect(after[key]).toBeCloseTo(before[key], 12);
  await expectQuat(page.getByTestId('readout-qp'), neg(mul(q, P)));
});

test('at q = 1 the axis n = q⃗ / |q⃗| is said to be undefined', async ({ page }) => {
  await gotoApp(page, STATE.replace('phi=40', 'phi=0'));
  await expect(page.getByTestId('readout-axis').locator('dd')).toContainText('undefined (');
  await expect(page.getByRole('note')).toContainText('is undefined (0 / 0)');
  await expectQuat(page.getByTestId('readout-conj'), P);
});

test('the unit chapter looks as it did (q beside −q, paused)', async ({ page }) => {
  await gotoApp(page, `${STATE}&neg=1`);
  await settle(page);
  await expect(page).toHaveScreenshot('unit.png');
});
