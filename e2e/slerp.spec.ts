import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { Quaternion } from 'three';
import { formatNumber, formatQuat } from '../src/components/format';
import { degToRad, fromPolar, interpolation, type Quat, vec3, Z_AXIS } from '../src/quaternion';
import { allMessages } from '../tests/messages';
import { expect, expectFormulasTypeset, gotoApp, settle, test } from './fixtures';
import { readQuat } from './readouts';

const { en, ru } = await allMessages();

// A fixed state, so that the expected numbers come from outside the page: q₀ · q₁ < 0 here,
// and t = φ/180° = 0.5.
const Q0 = fromPolar(Z_AXIS, degToRad(20));
const Q1 = fromPolar(vec3(1, 2, 2), degToRad(110));
const STATE = '?v=1&ch=slerp&lang=en&n0=0,0,1&phi0=20&n1=1,2,2&phi1=110&phi=90';

/** three.js's slerpQuaternions, w-first. */
function threeSlerp(a: Quat, b: Quat, t: number): Quat {
  const q = new Quaternion().slerpQuaternions(
    new Quaternion(a.x, a.y, a.z, a.w),
    new Quaternion(b.x, b.y, b.z, b.w),
    t,
  );
  return { w: q.w, x: q.x, y: q.y, z: q.z };
}

test('slerp at t = 0.5 is three.js’s, the short way to −q₁, at the speed 2Ω', async ({ page }) => {
  await gotoApp(page, STATE);
  await expect(page.getByTestId('readout-t').locator('dd')).toHaveText('0.50');
  await expect(page.getByTestId('readout-flipped').locator('dd')).toHaveText(
    en['slerp.readout.yes'],
  );
  const shown = await readQuat(page.getByTestId('readout-short'));
  const expected = threeSlerp(Q0, Q1, 0.5);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key]).toBeCloseTo(expected[key], 12);
  // The long way ends at the same rotation by the other way round: its turn is 360° − 2Ω.
  const shortTurn = Number(await page.getByTestId('readout-shortTurn').getAttribute('data-value'));
  const longTurn = Number(await page.getByTestId('readout-longTurn').getAttribute('data-value'));
  expect(shortTurn + longTurn).toBeCloseTo(2 * Math.PI, 12);
  const dot = Q0.w * Q1.w + Q0.x * Q1.x + Q0.y * Q1.y + Q0.z * Q1.z;
  expect(shortTurn).toBeCloseTo(2 * Math.acos(Math.abs(dot)), 12);
  // slerp's speed is its whole turn per unit t; nlerp's is not.
  const speed = Number(await page.getByTestId('speed-short').getAttribute('data-value'));
  expect(speed).toBeCloseTo(shortTurn, 6);
  await expect(page.getByTestId('speed-short')).toContainText(
    `${formatNumber((shortTurn * 180) / Math.PI, 1)}°`,
  );
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('q₁ → −q₁ changes the sign of q₀ · q₁ but not the path: the same short slerp', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const before = await readQuat(page.getByTestId('readout-short'));
  await page.getByRole('button', { name: en['slerp.negate'] }).click();
  await expect(page.getByTestId('readout-flipped').locator('dd')).toHaveText(
    en['slerp.readout.no'],
  );
  await expect(page).toHaveURL(/[?&]phi1=-70(&|$)/);
  const after = await readQuat(page.getByTestId('readout-short'));
  for (const key of ['w', 'x', 'y', 'z'] as const) expect(after[key]).toBeCloseTo(before[key], 12);
});

test('bad input is refused with a message, and changes nothing', async ({ page }) => {
  await gotoApp(page, STATE);
  const before = await page.getByTestId('readout-q1').getAttribute('data-quat');
  const angle = page.getByRole('textbox', { name: 'φ₁ in degrees' });
  await angle.fill('abc');
  await angle.press('Enter');
  await expect(page.getByRole('alert')).toHaveText(en['error.notNumber'].replace('{value}', 'abc'));
  const axis = page.getByRole('textbox', { name: en['control.axisTyped'].replace('{name}', 'q₁') });
  await axis.fill('0 0 0');
  await axis.press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: en['error.axisZero'] })).toBeVisible();
  await expect(page.getByTestId('readout-q1')).toHaveAttribute('data-quat', before ?? '');
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('q₁ = −q₀ and q₀ = q₁ are said plainly', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: en['slerp.preset.opposite'] }).click();
  await expect(page.getByTestId('slerp-degenerate')).toHaveText(en['slerp.degenerate.opposite']);
  // The long way is a full turn of the die.
  await expect(page.getByTestId('readout-longTurn').locator('dd')).toHaveText('360.0°');
  await page.getByRole('button', { name: en['slerp.preset.same'] }).click();
  await expect(page.getByTestId('slerp-degenerate')).toHaveText(en['slerp.degenerate.same']);
  await expect(page.getByTestId('readout-shortTurn').locator('dd')).toHaveText('0.0°');
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('the link keeps the ends, the picture, the way and t', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: en['slerp.view.die'] }).click();
  await page.getByRole('button', { name: en['slerp.method.euler'] }).click();
  const time = page.getByRole('textbox', { name: en['slerp.t.input'] });
  await time.fill('0.25');
  await time.press('Enter');
  await expect(page).toHaveURL(/[?&]sview=die(&|$)/);
  await expect(page).toHaveURL(/[?&]follow=euler(&|$)/);
  await expect(page).toHaveURL(/[?&]phi=45(&|$)/);
  const euler = await readQuat(page.getByTestId('readout-euler'));
  // The Euler blend at t = 0.25 from the core, built here from the same two ends.
  const way = interpolation(Q0, Q1);
  const expected = way.paths.euler(0.25);
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(euler[key]).toBeCloseTo(expected[key], 12);

  const link = page.url();
  await page.goto('about:blank');
  await gotoApp(page, `./${link.slice(link.indexOf('?'))}`);
  await expect(page.getByRole('button', { name: en['slerp.view.die'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(page.getByRole('button', { name: en['slerp.method.euler'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(page.getByTestId('readout-t').locator('dd')).toHaveText('0.25');
  await expect(page.getByTestId('readout-q1')).toContainText(formatQuat(Q1));
});

test('the answer is revealed, and the formulas are typeset with the core’s numbers', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: en['slerp.reveal'] }).click();
  await expect(page.getByRole('status').filter({ hasText: 'None of them' })).toBeVisible();
  const text = page.getByRole('complementary', { name: en['app.panel'] });
  await expectFormulasTypeset(text);
  await expect(text).toContainText('three.js');
});

test('in Russian: the same numbers with a decimal comma, and the plain sentence', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=slerp&lang=ru&n0=1,1,0&phi0=30&n1=1,1,0&phi1=-150&phi=90');
  const q0 = fromPolar(vec3(1, 1, 0), degToRad(30));
  await expect(page.getByTestId('readout-q0').locator('dd')).toHaveText(formatQuat(q0, 4, 'ru'));
  await expect(page.getByTestId('slerp-degenerate')).toHaveText(ru['slerp.degenerate.opposite']);
  await expect(page.getByTestId('readout-t').locator('dd')).toHaveText('0,50');
  await expect(page.getByTestId('readout-longTurn').locator('dd')).toHaveText('360,0°');
  // The words inside the formulas are Russian too.
  const text = page.getByRole('complementary', { name: ru['app.panel'] });
  await expect(text).toContainText(ru['slerp.formula.perUnit']);
  await expect(text).not.toContainText(en['slerp.formula.perUnit']);
});

for (const lang of ['en', 'ru'] as const) {
  for (const view of ['ball', 'sphere', 'die'] as const) {
    test(`the chapter passes axe: ${view} (${lang})`, async ({ page }) => {
      test.slow(); // axe over the whole panel, on a shared machine
      await gotoApp(page, `${STATE.replace('lang=en', `lang=${lang}`)}&sview=${view}`);
      const results = await new AxeBuilder({ page }).include('main').analyze();
      expect(results.violations).toEqual([]);
    });
  }
}

test('the ball looks as it did (t = 0.5, paused)', async ({ page }) => {
  await gotoApp(page, STATE);
  await settle(page);
  await expect(page).toHaveScreenshot('slerp-ball.png');
});

test('the 3-sphere shows ±q₁ as two points, keeps its picture in the link, and looks as it did', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: en['slerp.view.sphere'] }).click();
  await expect(page).toHaveURL(/[?&]sview=sphere(&|$)/);
  const sphereToggle = page.getByRole('checkbox', { name: en['slerp.toggle.sphere'] });
  await expect(sphereToggle).toBeChecked();
  await expect(page.getByRole('complementary', { name: en['app.panel'] })).toContainText(
    en['slerp.sphereView'].slice(0, 40),
  );
  await settle(page);
  await expect(page).toHaveScreenshot('slerp-sphere.png');
  await sphereToggle.uncheck();
  await expect(sphereToggle).not.toBeChecked();
  const link = page.url();
  await page.goto('about:blank');
  await gotoApp(page, `./${link.slice(link.indexOf('?'))}`);
  await expect(page.getByRole('button', { name: en['slerp.view.sphere'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(page.getByRole('checkbox', { name: en['slerp.toggle.sphere'] })).not.toBeChecked();
  await expect(page.locator('body')).not.toContainText('NaN');
});

/** Drags on the 3D view from its centre by (dx, dy) px. */
async function dragFromCentre(page: Page, dx: number, dy: number): Promise<void> {
  const box = await page.getByRole('img', { name: en['chapter.slerp.alt'] }).boundingBox();
  if (!box) throw new Error('the 3D view has no box');
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 8 });
  await page.mouse.up();
}

test('dragging the die turns q₁ at t = 1, or q₀ at t = 0, and the camera stays', async ({
  page,
}) => {
  await gotoApp(page, `${STATE}&sview=die`);
  await settle(page);
  const q0 = await page.getByTestId('readout-q0').getAttribute('data-quat');
  const q1 = await page.getByTestId('readout-q1').getAttribute('data-quat');
  await dragFromCentre(page, 90, 0);
  await expect(page.getByTestId('readout-t').locator('dd')).toHaveText('1.00');
  await expect(page.getByTestId('readout-q1')).not.toHaveAttribute('data-quat', q1 ?? '');
  await expect(page.getByTestId('readout-q0')).toHaveAttribute('data-quat', q0 ?? '');
  await expect(page).toHaveURL(/[?&]phi=180(&|$)/);
  expect(new URL(page.url()).searchParams.get('cam')).toBeNull();
  const turned = await readQuat(page.getByTestId('readout-q1'));
  const before = await readQuat(page.getByTestId('readout-q0'));
  // A drag turns from where it began: out and back to the start gives that orientation again
  // (to rounding: the end is kept as an axis and an angle, and read back from them).
  const gap = async () => {
    const now = await readQuat(page.getByTestId('readout-q1'));
    return Math.max(...(['w', 'x', 'y', 'z'] as const).map((k) => Math.abs(now[k] - turned[k])));
  };
  const box = await page.getByRole('img', { name: en['chapter.slerp.alt'] }).boundingBox();
  if (!box) throw new Error('the 3D view has no box');
  const centre = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.mouse.move(centre.x, centre.y);
  await page.mouse.down();
  await page.mouse.move(centre.x, centre.y + 70, { steps: 8 });
  await expect.poll(gap).toBeGreaterThan(0.05);
  await page.mouse.move(centre.x, centre.y, { steps: 8 });
  await page.mouse.up();
  await expect.poll(gap).toBeLessThan(1e-12);
  // Now q₀: t goes to 0, q₁ stays as it was dragged.
  await page.getByRole('button', { name: 'q₀', exact: true }).click();
  await expect(page).toHaveURL(/[?&]drag=q0(&|$)/);
  await dragFromCentre(page, -60, 40);
  await expect(page.getByTestId('readout-t').locator('dd')).toHaveText('0.00');
  await expect(page.getByTestId('readout-q0')).not.toHaveAttribute('data-quat', q0 ?? '');
  const q1After = await readQuat(page.getByTestId('readout-q1'));
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(q1After[key]).toBeCloseTo(turned[key], 12);
  // The ends are unit quaternions still, and the die shows q₀.
  const q0After = await readQuat(page.getByTestId('readout-q0'));
  expect(Math.hypot(q0After.w, q0After.x, q0After.y, q0After.z)).toBeCloseTo(1, 9);
  expect(Math.abs(q0After.w - before.w) + Math.abs(q0After.x - before.x)).toBeGreaterThan(1e-3);
  expect(new URL(page.url()).searchParams.get('cam')).toBeNull();
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('the die in Russian looks as it did (Euler angles, t = 0.5)', async ({ page }) => {
  await gotoApp(page, `${STATE.replace('lang=en', 'lang=ru')}&sview=die&follow=euler`);
  await settle(page);
  await expect(page).toHaveScreenshot('slerp-die-ru.png');
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 } });

  for (const lang of ['en', 'ru'] as const) {
    test(`nothing overflows sideways and axe passes (${lang})`, async ({ page }) => {
      await gotoApp(page, STATE.replace('lang=en', `lang=${lang}`));
      const overflow = await page.evaluate(
        () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
      );
      expect(overflow).toBeLessThanOrEqual(0);
      const results = await new AxeBuilder({ page }).include('main').analyze();
      expect(results.violations).toEqual([]);
    });

    test(`the ball on a phone looks as it did (${lang}, paused)`, async ({ page }) => {
      await gotoApp(page, STATE.replace('lang=en', `lang=${lang}`));
      await settle(page);
      await expect(page).toHaveScreenshot(`slerp-ball-phone-${lang}.png`);
    });
  }

  test('the phone bar moves t', async ({ page }) => {
    await gotoApp(page, STATE);
    const slider = page.getByRole('slider', { name: en['slerp.t.label'] });
    await slider.focus();
    await slider.press('ArrowRight');
    await expect(page).toHaveURL(/[?&]phi=91\.8(&|$)/);
  });
});
