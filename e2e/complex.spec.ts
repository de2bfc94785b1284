import { formatNumber } from '../src/components/format';
import {
  absComplex,
  argComplex,
  complex,
  degToRad,
  fromPolarComplex,
  mulComplex,
  wrapAngle,
} from '../src/quaternion';
import { expect, gotoApp, test } from './fixtures';

// A fixed state: z₁ = 1 e^{i30°}, z₂ = 1.5 e^{i45°}. Expected numbers come from the core.
const STATE = '?v=1&ch=complex&lang=en&z1=1,30&z2=1.5,45';
const Z1 = fromPolarComplex(1, degToRad(30));
const Z2 = fromPolarComplex(1.5, degToRad(45));

async function readComplex(page: import('@playwright/test').Page, id: string) {
  const el = page.getByTestId(`complex-${id}`);
  const [re, im, r, phi] = await Promise.all(
    ['data-re', 'data-im', 'data-r', 'data-phi'].map(async (a) => Number(await el.getAttribute(a))),
  );
  return { re: re ?? Number.NaN, im: im ?? Number.NaN, r: r ?? Number.NaN, phi: phi ?? Number.NaN };
}

test('moving z₁ from the keyboard makes the product (r₁r₂, φ₁ + φ₂)', async ({ page }) => {
  await gotoApp(page, STATE);
  const point = page.getByRole('slider', { name: 'Point z₁' });
  await point.focus();
  for (const key of ['ArrowRight', 'ArrowRight', 'ArrowRight', 'ArrowUp', 'ArrowUp'])
    await point.press(key);
  // The same steps of 0.1, in the same order, as the page takes them.
  const z1 = complex(Z1.re + 0.1 + 0.1 + 0.1, Z1.im + 0.1 + 0.1);
  const r = absComplex(z1) * absComplex(Z2);
  const phi = argComplex(z1) + argComplex(Z2);
  await expect(page.getByTestId('complex-product').locator('dd')).toContainText(
    `r = ${formatNumber(r)}, φ = ${formatNumber((phi * 180) / Math.PI, 1)}°`,
  );
  const shown = await readComplex(page, 'product');
  expect(shown.r).toBeCloseTo(r, 12);
  expect(wrapAngle(shown.phi - phi)).toBeCloseTo(0, 12);
  const product = mulComplex(z1, Z2);
  expect(shown.re).toBeCloseTo(product.re, 12);
  expect(shown.im).toBeCloseTo(product.im, 12);
  await expect(point).toHaveAttribute(
    'aria-valuenow',
    String(Math.round(absComplex(z1) * 100) / 100),
  );
  await expect(page).toHaveURL(/z1=1\.3\d*,/);
});

test('a typed modulus sets r, and the product’s r follows', async ({ page }) => {
  await gotoApp(page, STATE);
  const box = page.getByRole('textbox', { name: 'r of z₂' });
  await box.fill('2');
  await box.press('Enter');
  await expect(page.getByRole('slider', { name: 'Modulus r of z₂' })).toHaveValue('2');
  const shown = await readComplex(page, 'product');
  expect(shown.r).toBeCloseTo(2, 12);
  await expect(page.getByTestId('complex-rule')).toContainText('r₁r₂ = 2.0000, φ₁ + φ₂ = 75.0°');
});

test('a factor cannot leave the disc of radius 3, from the keyboard or typed', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=complex&lang=en&z1=2.9,0&z2=1,0');
  const point = page.getByRole('slider', { name: 'Point z₁' });
  await point.focus();
  for (let i = 0; i < 5; i++) await point.press('ArrowRight');
  await expect(point).toHaveAttribute('aria-valuenow', '3');
  const box = page.getByRole('textbox', { name: 'r of z₂' });
  await box.fill('7');
  await box.press('Enter');
  expect((await readComplex(page, 'z2')).r).toBeCloseTo(3, 12);
});

test('dragging z₂ with the pointer moves it and the product', async ({ page }) => {
  await gotoApp(page, STATE);
  const before = await readComplex(page, 'z2');
  const handle = page.getByRole('slider', { name: 'Point z₂' });
  const box = await handle.boundingBox();
  if (!box) throw new Error('z₂ has no box');
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 40, y + 20, { steps: 4 });
  await page.mouse.up();
  const after = await readComplex(page, 'z2');
  expect(after.re).toBeGreaterThan(before.re + 0.05);
  expect(after.im).toBeLessThan(before.im - 0.02);
  await expect(handle).toBeFocused();
  const product = await readComplex(page, 'product');
  const expected = mulComplex(Z1, complex(after.re, after.im));
  expect(product.re).toBeCloseTo(expected.re, 12);
  expect(product.im).toBeCloseTo(expected.im, 12);
});

test('z₂ = i turns z₁ a quarter turn; z₂ = z̄₁ gives |z₁|² on the real axis', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'i (a quarter turn)' }).click();
  let product = await readComplex(page, 'product');
  expect(product.r).toBeCloseTo(1, 12);
  expect(product.phi).toBeCloseTo(degToRad(120), 12);
  await page.getByRole('button', { name: 'z̄₁ (the mirror of z₁)' }).click();
  product = await readComplex(page, 'product');
  expect(product.re).toBeCloseTo(1, 12);
  expect(product.im).toBeCloseTo(0, 12);
});

test('a locked figure keeps its points where the link put them', async ({ page }) => {
  await gotoApp(page, `${STATE}&lock=1`);
  const point = page.getByRole('slider', { name: 'Point z₁' });
  await expect(point).toHaveAttribute('aria-disabled', 'true');
  await point.focus();
  await point.press('ArrowRight');
  expect((await readComplex(page, 'z1')).re).toBeCloseTo(Z1.re, 15);
});

test('the chapter is in Russian after switching language', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByRole('slider', { name: 'Точка z₁' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Отдалить' })).toBeVisible();
  await expect(page.getByRole('heading', { level: 2 })).toContainText('Комплексные числа');
});

test('the plane looks as it should', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('slider', { name: 'Point z₁' }).focus();
  await expect(page.getByTestId('complex-figure')).toHaveScreenshot('complex.png');
});

for (const [width, height] of [
  [390, 844],
  [1280, 800],
] as const) {
  test(`the axes' names stay clear of the zoom buttons at ${width}×${height}`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await gotoApp(page, STATE);
    const figure = page.getByTestId('complex-figure');
    const names = figure.locator('svg text').filter({ hasText: /^(Re|Im)$/ });
    await expect(names).toHaveCount(2);
    const buttons = figure.getByRole('button', { name: /^Zoom (in|out)$/ });
    await expect(buttons).toHaveCount(2);
    for (const name of await names.all()) {
      const a = await name.boundingBox();
      for (const button of await buttons.all()) {
        const b = await button.boundingBox();
        if (!a || !b) throw new Error('an axis name or a zoom button has no box');
        const apart =
          a.x + a.width <= b.x ||
          b.x + b.width <= a.x ||
          a.y + a.height <= b.y ||
          b.y + b.height <= a.y;
        expect(apart, `${await name.textContent()} under ${await button.textContent()}`).toBe(true);
      }
    }
  });
}
