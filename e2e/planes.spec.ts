import type { Page } from '@playwright/test';
import { formatDegrees } from '../src/components/format';
import { degToRad, fromPolar, mul, normalizeVec3, planeTurn, vec3 } from '../src/quaternion';
import { expect, expectFormulasTypeset, gotoApp, settle, test } from './fixtures';

/** The frame buttons (a chapter's text may also hold a glossary term named q-frame). */
const frameSwitch = (page: import('@playwright/test').Page) =>
  page.getByRole('group', { name: 'Frame', exact: true });

// A fixed state, so that the expected numbers come from the core and not from the page.
const N = normalizeVec3(vec3(-1, 1, 1));
const M = normalizeVec3(vec3(1, 2, 3));
const STATE = '?v=1&ch=planes&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';

async function expectTurn(page: Page, plane: 'wz' | 'xy', rad: number) {
  const readout = page.getByTestId(`turn-${plane}`);
  await expect(readout).toHaveText(formatDegrees(rad));
  expect(Number(await readout.getAttribute('data-value'))).toBeCloseTo(rad, 9);
}

test('the chapter opens in the q-frame with both planes turned by φ', async ({ page }) => {
  await gotoApp(page, STATE);
  await expect(frameSwitch(page).getByRole('button', { name: 'q-frame' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expectTurn(page, 'wz', degToRad(40));
  await expectTurn(page, 'xy', degToRad(40));
  await expect(page.getByTestId('turn-check')).toContainText('Both planes turned by φ = 40.0°');
});

test('moving φ by the keyboard changes both turns to the new φ', async ({ page }) => {
  await gotoApp(page, STATE);
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('45');
  await expectTurn(page, 'wz', degToRad(45));
  await expectTurn(page, 'xy', degToRad(45));
  for (const key of ['PageUp', 'PageUp', 'End']) await slider.press(key);
  const phi = degToRad(Number(await slider.inputValue()));
  await expectTurn(page, 'wz', phi);
  await expectTurn(page, 'xy', phi);
  await expect(page.getByTestId('turn-check')).toContainText(`φ = ${formatDegrees(phi)}`);
});

test('in the world frame the turns are the core’s, which need not be φ', async ({ page }) => {
  await gotoApp(page, STATE);
  const world = frameSwitch(page).getByRole('button', { name: 'World' });
  await world.focus();
  await page.keyboard.press('Enter');
  await expect(world).toHaveAttribute('aria-pressed', 'true');
  const p = fromPolar(M, degToRad(60));
  const turn = planeTurn(p, mul(fromPolar(N, degToRad(40)), p));
  await expectTurn(page, 'wz', turn.wz ?? Number.NaN);
  await expectTurn(page, 'xy', turn.xy ?? Number.NaN);
  await expect(page.getByTestId('turn-check')).toContainText('need not equal');
});

test('the panels are images named from the dictionary, and the trace grows as φ plays', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const wz = page.getByRole('img', { name: /^The \(w, z\) plane in the q-frame/ });
  const xy = page.getByRole('img', { name: /^The \(x, y\) plane in the q-frame/ });
  await expect(wz).toBeVisible();
  await expect(xy).toBeVisible();
  await expect(wz).toHaveAccessibleDescription(/qp’s part is p’s turned by 40\.0°/);
  // The whole path is drawn; the trace appears once φ has moved.
  await expect(wz.locator('polyline')).toHaveCount(1);
  const play = page.getByRole('button', { name: 'Play φ' });
  await play.focus();
  await page.keyboard.press('Enter');
  // Playing until the trace has appeared in both panels, then pausing: φ has moved on.
  await expect(wz.locator('polyline')).toHaveCount(2);
  await expect(xy.locator('polyline')).toHaveCount(2);
  await page.getByRole('button', { name: 'Pause φ' }).press('Enter');
  await expect(page.getByRole('button', { name: 'Play φ' })).toBeVisible();
  await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).not.toHaveValue('40');
  await expect(wz.locator('polyline')).toHaveCount(2);
  await expect(xy.locator('polyline')).toHaveCount(2);
});

test('the chapter reads in Russian', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByRole('img', { name: /^Плоскость \(w, z\)/ })).toBeVisible();
  await expect(page.getByTestId('turn-check')).toContainText('Обе плоскости повернулись');
});

test('looks the same in the q-frame', async ({ page }) => {
  await gotoApp(page, STATE);
  await expectFormulasTypeset(page.getByRole('main'));
  await page.evaluate(() => document.fonts.ready);
  await settle(page);
  await expect(page).toHaveScreenshot('planes.png');
});
