import { texNumber } from '../src/components/tex';
import { degToRad, fromPolar, mul, vec3 } from '../src/quaternion';
import { chapterFigure, expect, expectFormulasTypeset, gotoApp, test } from './fixtures';
import { readQuat } from './readouts';

const N = vec3(-1, 1, 1);
const M = vec3(1, 2, 3);
const STATE = '?v=1&ch=matrices&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';
const CHECKS = ['rotation', 'apply', 'complex', 'real'] as const;

async function expectChecksBelow(page: import('@playwright/test').Page, tolerance: number) {
  for (const id of CHECKS) {
    for (const testId of [`matrices-check-${id}`, `matrices-diff-${id}`]) {
      const value = Number(await page.getByTestId(testId).getAttribute('data-value'));
      expect(value, testId).toBeGreaterThanOrEqual(0);
      expect(value, testId).toBeLessThan(tolerance);
    }
  }
}

test('every matrix check is below 1e−12, before and after moving φ and θ', async ({ page }) => {
  await gotoApp(page, STATE);
  await expectChecksBelow(page, 1e-12);
  const phi = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await phi.focus();
  for (let i = 0; i < 4; i++) await phi.press('ArrowRight');
  await expect(phi).toHaveValue('44');
  const theta = page.getByRole('slider', { name: 'Quaternion angle θ of p' });
  await theta.focus();
  await theta.press('End');
  await expectChecksBelow(page, 1e-12);
  const expected = mul(fromPolar(N, degToRad(44)), fromPolar(M, degToRad(180)));
  const shown = await readQuat(page.getByTestId('readout-qp'));
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], 12);
});

test('the 4×4 form shows q’s own components in its first column', async ({ page }) => {
  await gotoApp(page, STATE);
  await expectFormulasTypeset(chapterFigure(page, 'Matrices'));
  const q = fromPolar(N, degToRad(40));
  const section = page.getByRole('region', { name: 'The 4×4 real form' });
  for (const c of [q.w, q.x, q.y, q.z])
    await expect(section).toContainText(texNumber(c).replace('-', '−'));
});

test('at φ = 180° the rotation matrix is the identity and the checks still hold', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const box = page.getByRole('textbox', { name: 'φ in degrees' });
  await box.fill('180');
  await box.press('Enter');
  await expect(page.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('180');
  await expectChecksBelow(page, 1e-12);
  await expect(page.getByTestId('readout-q').locator('dd')).toHaveText(
    '−1.0000 + 0.0000i + 0.0000j + 0.0000k',
  );
});

test('the chapter is in Russian after switching language', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByText('Вещественная форма 4×4')).toBeVisible();
  await expect(page.getByRole('slider', { name: 'Угол φ кватерниона q' })).toBeVisible();
});

test('the matrices look as they should', async ({ page }) => {
  await gotoApp(page, STATE);
  await expectFormulasTypeset(chapterFigure(page, 'Matrices'));
  await expect(chapterFigure(page, 'Matrices')).toHaveScreenshot('matrices.png');
});
