import type { Locator, Page } from '@playwright/test';
import {
  degToRad,
  fromPolar,
  fromVector,
  inv,
  mul,
  normalizeVec3,
  planeTurn,
  type Quat,
  specialFrame,
  turnQuat,
  vec3,
} from '../src/quaternion';
import { expect, gotoApp, test } from './fixtures';

// A fixed state, so that the expected numbers come from the core and not from the page.
const N = normalizeVec3(vec3(-1, 1, 1));
const M = normalizeVec3(vec3(1, 2, 3));
const P = fromPolar(M, degToRad(60));
const STATE = 'v=1&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';

const phiSlider = (page: Page) => page.getByRole('slider', { name: 'Quaternion angle φ of q' });

/** The two steps p → p q⁻¹ → q (p q⁻¹) in q's special frame, computed by the core alone. */
function stepTurns(phiDeg: number) {
  const q = fromPolar(N, degToRad(phiDeg));
  const frame = specialFrame(fromVector(N), fromVector(M)).rotation;
  const inFrame = (a: Quat) => turnQuat(frame, a);
  const half = mul(P, inv(q));
  return {
    one: planeTurn(inFrame(P), inFrame(half)),
    two: planeTurn(inFrame(half), inFrame(mul(q, half))),
  };
}

async function turnOf(arc: Locator): Promise<number> {
  return Number(await arc.getAttribute('data-turn'));
}

async function expectSteps(page: Page, phiDeg: number) {
  const core = stepTurns(phiDeg);
  // The core itself: (w, z) goes −φ and comes back by +φ; (x, y) goes +φ and +φ again.
  expect(core.one.wz).toBeCloseTo(degToRad(-phiDeg), 12);
  expect(core.two.wz).toBeCloseTo(degToRad(phiDeg), 12);
  expect(core.one.xy).toBeCloseTo(degToRad(phiDeg), 12);
  expect(core.two.xy).toBeCloseTo(degToRad(phiDeg), 12);
  const figure = page.getByRole('figure', { name: /two steps/ });
  const wz = figure.getByTestId('steps-wz');
  const xy = figure.getByTestId('steps-xy');
  const shown = (n: string) => n.replace('-', '\u2212');
  await expect(wz.getByTestId('arc-1')).toHaveText('−φ');
  await expect(wz.getByTestId('arc-2')).toHaveText('+φ');
  await expect(xy.getByTestId('arc-1')).toHaveText('+φ');
  await expect(xy.getByTestId('arc-2')).toHaveText('+φ');
  await expect(wz).toContainText(`−φ = ${shown(`-${phiDeg.toFixed(1)}`)}°`);
  await expect(wz).toContainText(`+φ = ${phiDeg.toFixed(1)}°`);
  await expect(xy).toContainText(`2φ = ${(2 * phiDeg).toFixed(1)}°`);
  expect(await turnOf(wz.getByTestId('arc-1'))).toBeCloseTo(core.one.wz ?? Number.NaN, 10);
  expect(await turnOf(wz.getByTestId('arc-2'))).toBeCloseTo(core.two.wz ?? Number.NaN, 10);
  expect(await turnOf(xy.getByTestId('arc-1'))).toBeCloseTo(core.one.xy ?? Number.NaN, 10);
  expect(await turnOf(xy.getByTestId('arc-2'))).toBeCloseTo(core.two.xy ?? Number.NaN, 10);
}

test('the rotation chapter shows its two steps on the 2+2 planes: −φ, +φ and +φ, +φ', async ({
  page,
}) => {
  await gotoApp(page, `?ch=rotation&${STATE}`);
  await expectSteps(page, 40);
  const slider = phiSlider(page);
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('45');
  await expectSteps(page, 45);
});

for (const chapter of ['left', 'right', 'reciprocity']) {
  test(`${chapter} multiplication does not speak of a rotation by 2φ`, async ({ page }) => {
    await gotoApp(page, `?ch=${chapter}&${STATE}`);
    // The chapter's own readout of the turn is there, so the page is not merely unloaded.
    await expect(page.getByTestId('action-angles')).toBeVisible();
    await expect(page.getByText(/rotation angle 2/)).toHaveCount(0);
  });
}

test('left multiplication says it turns by φ itself', async ({ page }) => {
  await gotoApp(page, `?ch=left&${STATE}`);
  await expect(page.getByTestId('action-angles')).toHaveText(
    'quaternion angle φ = 40.0°; qp turns the part of p across n by φ = 40.0°',
  );
});

for (const chapter of ['rotation', 'matrices']) {
  test(`${chapter} names the rotation angle 2φ under φ’s slider, wrapped`, async ({ page }) => {
    await gotoApp(page, `?ch=${chapter}&${STATE.replace('phi=40', 'phi=100')}`);
    await expect(page.getByText('rotation angle 2φ = −160.0°', { exact: true })).toBeVisible();
  });
}

test('the worked example names its rotation by 2φ = 140°', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=example&lang=en');
  await expect(page.getByText(/this q rotates by 140°/)).toBeVisible();
});

test('the unit chapter names its two other quaternions apart', async ({ page }) => {
  await gotoApp(page, `?ch=unit&${STATE}&neg=1`);
  const otherSign = page.getByTestId('unit-point-otherSign');
  const negQ = page.getByTestId('unit-point-negQ');
  await expect(otherSign).toHaveText('−q̄');
  await expect(negQ).toHaveText('−q');
  expect(await otherSign.getAttribute('fill')).not.toBe(await negQ.getAttribute('fill'));
  await expect(page.getByTestId('unit-text-otherSign')).toContainText('−q̄ = −q₀ + q₁i + q₂j + q₃k');
  await expect(page.getByTestId('unit-text-negQ')).toContainText('−q = −q₀ − q₁i − q₂j − q₃k');
});

test('“Add 180° to φ” says where φ will go, wrapped, and goes there', async ({ page }) => {
  await gotoApp(page, `?ch=unit&${STATE}`);
  const add = page.getByRole('button', { name: 'Add 180° to φ' });
  await expect(add).toContainText('φ → −140.0°');
  await add.focus();
  await add.press('Enter');
  await expect(phiSlider(page)).toHaveValue('-140');
  await expect(add).toContainText('φ → 40.0°');
});
