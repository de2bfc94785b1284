import AxeBuilder from '@axe-core/playwright';
import type { Locator, Page } from '@playwright/test';
import { fieldLinking, fieldView } from '../src/chapters/sphere/model';
import { texts as en } from '../src/chapters/sphere/texts.en';
import { texts as ru } from '../src/chapters/sphere/texts.ru';
import { formatNumber } from '../src/components/format';
import {
  degToRad,
  derive,
  fromPolar,
  mul,
  stereographic,
  type Vec3,
  vec3,
} from '../src/quaternion';
import { expect, expectFormulasTypeset, gotoApp, settle, test } from './fixtures';

// A fixed state (the round torus, n ⊥ m), so that the expected numbers come from the core.
const N = vec3(0, 0, 1);
const M = vec3(1, 0, 0);
const STATE = '?v=1&ch=sphere&lang=en&phi=60&n=0,0,1&theta=45&m=1,0,0';
const P = fromPolar(M, degToRad(45));

async function expectPoint(readout: Locator, expected: Vec3 | null) {
  if (expected === null) {
    await expect(readout).toHaveAttribute('data-vec', 'infinity');
    return;
  }
  const text = `(${formatNumber(expected.x, 3)}, ${formatNumber(expected.y, 3)}, ${formatNumber(expected.z, 3)})`;
  await expect(readout.locator('dd')).toHaveText(text);
  const shown = ((await readout.getAttribute('data-vec')) ?? '').split(',').map(Number);
  expect(shown).toHaveLength(3);
  [expected.x, expected.y, expected.z].forEach((c, i) => {
    expect(shown[i]).toBeCloseTo(c, 12);
  });
}

async function expectLinking(page: Page, expected: number) {
  const readout = page.getByTestId('readout-linking');
  await expect(readout.locator('dd')).toContainText(expected > 0 ? '+1' : '\u22121');
  const d = derive({ n: N, phi: degToRad(60), m: M, theta: degToRad(45) });
  const core = fieldLinking(d, fieldView(d, expected > 0 ? 'left' : 'right', 6));
  expect(Number(await readout.getAttribute('data-value'))).toBeCloseTo(core ?? Number.NaN, 9);
  expect(Math.abs((core ?? 0) - expected)).toBeLessThan(0.05);
}

test('q, p and qp are drawn where σ puts them, and q moves along n by tan(φ/2)', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const q = fromPolar(N, degToRad(60));
  await expectPoint(page.getByTestId('readout-sigmaQ'), stereographic(q));
  await expectPoint(page.getByTestId('readout-sigmaP'), stereographic(P));
  await expectPoint(page.getByTestId('readout-sigmaQp'), stereographic(mul(q, P)));
  const slider = page.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('65');
  const moved = fromPolar(N, degToRad(65));
  const along = Math.tan(degToRad(65) / 2);
  await expectPoint(page.getByTestId('readout-sigmaQ'), vec3(0, 0, along));
  await expectPoint(page.getByTestId('readout-sigmaQp'), stereographic(mul(moved, P)));
  await expectFormulasTypeset(page.getByRole('main'));
});

test('left fibres link with +1 and right fibres with −1, and the link keeps the choice', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  await expectLinking(page, 1);
  const right = page.getByRole('button', { name: en['sphere.field.right'] });
  await right.focus();
  await page.keyboard.press('Enter');
  await expect(right).toHaveAttribute('aria-pressed', 'true');
  await expectLinking(page, -1);
  // The planes beside it now show pq, which turns (x, y) the other way.
  await expect(page.getByTestId('sphere-plane-xy')).toContainText(/pq is p turned by −\d/);
  await expect(page.getByTestId('sphere-plane-wz')).toContainText(/pq is p turned by \d/);
  const count = page.getByRole('slider', { name: 'Fibres in the field' });
  await expect(count).toHaveValue('6');
  await count.focus();
  for (let i = 0; i < 3; i++) await count.press('ArrowLeft');
  await expect(count).toHaveValue('3');
  await expect.poll(() => new URL(page.url()).searchParams.get('fib')).toBe('3');
  expect(new URL(page.url()).searchParams.get('rfib')).toBe('1');
  // The link opens the same choice.
  await gotoApp(page, `./${new URL(page.url()).search}`);
  await expect(page.getByRole('slider', { name: 'Fibres in the field' })).toHaveValue('3');
  await expect(page.getByRole('button', { name: en['sphere.field.right'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
});

test('the prediction is revealed on request', async ({ page }) => {
  await gotoApp(page, STATE);
  const reveal = page.getByRole('button', { name: en['sphere.reveal'] });
  await reveal.focus();
  await page.keyboard.press('Enter');
  await expect(page.getByRole('status').filter({ hasText: 'Villarceau' })).toBeVisible();
});

for (const [lang, dict] of [
  ['en', en],
  ['ru', ru],
] as const) {
  test(`the degenerate cases are said plainly (${lang})`, async ({ page }) => {
    await gotoApp(
      page,
      `${STATE.replace('lang=en', `lang=${lang}`)}`.replace('theta=45', 'theta=180'),
    );
    await expect(
      page.getByRole('note').filter({ hasText: dict['sphere.degenerate.pMinusOne'] }),
    ).toBeVisible();
    await expectPoint(page.getByTestId('readout-sigmaP'), null);
    await gotoApp(page, `${STATE.replace('lang=en', `lang=${lang}`)}`.replace('phi=60', 'phi=180'));
    await expect(
      page.getByRole('note').filter({ hasText: dict['sphere.degenerate.qMinusOne'] }),
    ).toBeVisible();
    await gotoApp(
      page,
      `${STATE.replace('lang=en', `lang=${lang}`)}`.replace('m=1,0,0', 'm=0,0,1'),
    );
    await expect(
      page.getByRole('note').filter({ hasText: dict['sphere.degenerate.parallel'] }),
    ).toBeVisible();
    await expect(
      page.getByRole('note').filter({ hasText: dict['sphere.degenerate.line'] }),
    ).toBeVisible();
    await expect(page.getByRole('main')).not.toContainText('NaN');
  });

  test(`axe finds no serious or critical violation in the 3-sphere (${lang})`, async ({ page }) => {
    await gotoApp(page, STATE.replace('lang=en', `lang=${lang}`));
    const results = await new AxeBuilder({ page })
      .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'])
      .analyze();
    const serious = results.violations.filter(
      (v) => v.impact === 'serious' || v.impact === 'critical',
    );
    expect(
      serious.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
    ).toEqual([]);
  });
}

test('the 2+2 panels show both planes turned by φ', async ({ page }) => {
  await gotoApp(page, STATE);
  const figure = page.getByRole('figure', { name: en['sphere.plane.figure'] });
  await expect(figure.getByText('qp is p turned by 60.0°; φ = 60.0°')).toHaveCount(2);
});

test('the 3-sphere looks as it did (paused)', async ({ page }) => {
  await gotoApp(page, STATE);
  await expectFormulasTypeset(page.getByRole('main'));
  await page.evaluate(() => document.fonts.ready);
  await settle(page);
  await expect(page).toHaveScreenshot('sphere.png');
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  test('the 3-sphere looks as it did in Russian (paused)', async ({ page }) => {
    await gotoApp(page, STATE.replace('lang=en', 'lang=ru'));
    await page.evaluate(() => document.fonts.ready);
    await settle(page);
    await expect(page).toHaveScreenshot('sphere-phone-ru.png');
  });
});
