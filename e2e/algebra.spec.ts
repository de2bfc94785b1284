import AxeBuilder from '@axe-core/playwright';
import { degToRad, fromPolar, mul, vec3 } from '../src/quaternion';
import { chapterFigure, expect, expectFormulasTypeset, gotoApp, test } from './fixtures';
import { readQuat } from './readouts';

const STATE = '?v=1&ch=algebra&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';
const MINUS = '\u2212';

test('picking row j and column i from the keyboard shows j · i = −k', async ({ page }) => {
  await gotoApp(page, STATE);
  const rows = page.getByRole('group', { name: 'Left factor (row)' });
  const columns = page.getByRole('group', { name: 'Right factor (column)' });
  // Start: i · j = k. The arrow keys move a radio group's choice.
  await expect(page.getByTestId('algebra-pick')).toHaveText('i · j = k');
  await rows.getByRole('radio', { name: 'i' }).focus();
  await page.keyboard.press('ArrowRight');
  await expect(rows.getByRole('radio', { name: 'j' })).toBeChecked();
  await columns.getByRole('radio', { name: 'j' }).focus();
  await page.keyboard.press('ArrowLeft');
  await expect(columns.getByRole('radio', { name: 'i' })).toBeChecked();
  await expect(page.getByTestId('algebra-pick')).toHaveText(`j · i = ${MINUS}k`);
  await expect(page.getByTestId('algebra-pick')).toHaveAttribute('data-sign', '-1');
  await expect(page.getByText('against the cycle')).toBeVisible();
});

test('every cell follows Hamilton’s rules, and clicking one picks it', async ({ page }) => {
  await gotoApp(page, STATE);
  const hamilton: Record<string, string> = {
    'i · i': `${MINUS}1`,
    'i · k': `${MINUS}j`,
    'k · i': 'j',
    'j · k': 'i',
    'k · j': `${MINUS}i`,
    '1 · k': 'k',
  };
  for (const [factors, product] of Object.entries(hamilton)) {
    await expect(page.getByRole('button', { name: `${factors} = ${product}` })).toBeVisible();
  }
  await page.getByRole('button', { name: 'k · j = −i' }).click();
  await expect(page.getByTestId('algebra-pick')).toHaveText(`k · j = ${MINUS}i`);
  await expect(
    page.getByRole('group', { name: 'Left factor (row)' }).getByRole('radio', { name: 'k' }),
  ).toBeChecked();
});

test('the five terms of (5.2) sum to the product qp of the core', async ({ page }) => {
  await gotoApp(page, STATE);
  const expected = mul(
    fromPolar(vec3(-1, 1, 1), degToRad(40)),
    fromPolar(vec3(1, 2, 3), degToRad(60)),
  );
  const shown = await readQuat(page.getByTestId('readout-qp'));
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], 14);
  const phi = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await phi.focus();
  for (let i = 0; i < 3; i++) await phi.press('ArrowLeft');
  await expect(phi).toHaveValue('37');
  const moved = mul(
    fromPolar(vec3(-1, 1, 1), degToRad(37)),
    fromPolar(vec3(1, 2, 3), degToRad(60)),
  );
  await expect
    .poll(async () => (await readQuat(page.getByTestId('readout-qp'))).w)
    .toBeCloseTo(moved.w, 14);
  const after = await readQuat(page.getByTestId('readout-qp'));
  for (const key of ['w', 'x', 'y', 'z'] as const) expect(after[key]).toBeCloseTo(moved[key], 14);
});

test('the rotated basis: i′j′ is within about 1e−5 of k′', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('radio', { name: 'the rotated basis i′, j′, k′ (4.1.7–4.1.10)' }).check();
  const distance = page.getByTestId('algebra-basis-distance');
  await expect(distance).toBeVisible();
  const value = Number(await distance.getAttribute('data-value'));
  expect(value).toBeGreaterThan(1e-7);
  expect(value).toBeLessThan(2e-5);
  await expect(
    page.getByText(/turned by 70\.\d° about the axis \(−0\.56\d, −0\.75\d, −0\.33\d\)/),
  ).toBeVisible();
  const turn = page.getByRole('slider', { name: 'Turn i, j, k towards i′, j′, k′' });
  await turn.focus();
  await turn.press('Home');
  await expect(page.getByTestId('algebra-turned-distance')).toContainText('At 0% of the turn');
  expect(
    Number(await page.getByTestId('algebra-turned-distance').getAttribute('data-value')),
  ).toBeLessThan(1e-15);
});

test('the rotated-basis view has no serious accessibility problem', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('radio', { name: 'the rotated basis i′, j′, k′ (4.1.7–4.1.10)' }).check();
  await expectFormulasTypeset(page.getByRole('complementary', { name: 'Chapter panel' }));
  const results = await new AxeBuilder({ page }).include('main').analyze();
  const serious = results.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
  expect(serious).toEqual([]);
});

test('a a⁻¹ = 1 for a quaternion of any length', async ({ page }) => {
  await gotoApp(page, STATE);
  const check = page.getByTestId('algebra-inverse-check');
  expect(Number(await check.getAttribute('data-value'))).toBeLessThan(1e-15);
  const box = page.getByRole('textbox', { name: 's, the length of a' });
  await box.fill('0.5');
  await box.press('Enter');
  await expect(
    page.getByRole('slider', { name: 'Length s of a = s·q (for the inverse)' }),
  ).toHaveValue('0.5');
  expect(Number(await check.getAttribute('data-value'))).toBeLessThan(1e-15);
  await expect(
    page.getByRole('region', { name: 'Conjugate, norm and inverse (5.3)–(5.6)' }),
  ).toContainText('0.2500');
});

test('the chapter is in Russian after switching language', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByRole('group', { name: 'Левый множитель (строка)' })).toBeVisible();
  await expect(page.getByText('Переставьте их — и знак сменится')).toBeVisible();
});

test('the table and the head-to-tail arrows look as they should', async ({ page }) => {
  await gotoApp(page, STATE);
  await expectFormulasTypeset(page.getByRole('complementary', { name: 'Chapter panel' }));
  await expect(chapterFigure(page, 'Algebra')).toHaveScreenshot('algebra.png');
});
