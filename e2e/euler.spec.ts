import type { Page } from '@playwright/test';
import { Euler, Quaternion } from 'three';
import { degToRad, fromEuler, type Quat } from '../src/quaternion';
import { allMessages } from '../tests/messages';
import { expect, gotoApp, test } from './fixtures';
import { readQuat } from './readouts';

const { en, ru } = await allMessages();

type Dictionary = typeof en;

/** The name of one angle's slider, as the chapter writes it. */
function angleName(
  d: Dictionary,
  key: 'euler.angle.first' | 'euler.angle.second' | 'euler.angle.third',
  symbol: string,
  axis: string,
  name = '',
): string {
  return d[key].replace('{symbol}', symbol).replace('{axis}', axis).replace('{name}', name);
}

const PITCH = angleName(en, 'euler.angle.second', 'β', 'y', en['euler.angle.pitch']);

async function expectRotation(page: Page, expected: Quat): Promise<void> {
  await expect
    .poll(async () => {
      const shown = await readQuat(page.getByTestId('readout-rotation'));
      const s =
        Math.sign(
          shown.w * expected.w + shown.x * expected.x + shown.y * expected.y + shown.z * expected.z,
        ) || 1;
      return Math.max(
        Math.abs(shown.w - s * expected.w),
        Math.abs(shown.x - s * expected.x),
        Math.abs(shown.y - s * expected.y),
        Math.abs(shown.z - s * expected.z),
      );
    })
    .toBeLessThan(1e-12);
}

test('a link opens the order and the angles, and the quaternion is three.js’s', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=euler&lang=en&eorder=XYZ&ea=10&eb=20&ec=30');
  await expect(page.getByRole('button', { name: en['euler.order.XYZ'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  const three = new Quaternion().setFromEuler(
    new Euler(degToRad(10), degToRad(20), degToRad(30), 'XYZ'),
  );
  await expectRotation(page, { w: three.w, x: three.x, y: three.y, z: three.z });
  await expect(page.getByTestId('euler-readback')).toContainText('10.0°, 20.0°, 30.0°');
  await expect(page.getByTestId('euler-lock')).toHaveCount(0);
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('a slider moves the readout and the link', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=euler&lang=en');
  const pitch = page.getByRole('slider', { name: PITCH, exact: true });
  await pitch.focus();
  await pitch.press('ArrowRight');
  await expectRotation(
    page,
    fromEuler({
      order: 'ZYX',
      frame: 'intrinsic',
      angles: [degToRad(30), degToRad(41), degToRad(20)],
    }),
  );
  await expect(page).toHaveURL(/[?&]eb=41(&|$)/);
});

test('at pitch 90° the rings lock: the note, the branch, and no NaN', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=euler&lang=en');
  await page.getByRole('button', { name: en['euler.toLock'].replace('{value}', '90°') }).click();
  const note = page.getByTestId('euler-lock');
  await expect(note).toContainText(en['euler.lock.title']);
  // Yaw 30°, roll 20°: only yaw − roll = 10° is left, and the reading puts it in α.
  await expect(page.getByTestId('euler-readback')).toContainText('10.0°, 90.0°, 0.0°');
  await expect(page.getByTestId('euler-readback')).toContainText('α − γ = 10.0°');
  await expect(page.locator('body')).not.toContainText('NaN');
  // Typing a value next to the lock leaves it, and says how close it is.
  const box = page.getByRole('textbox', { name: en['control.angleInput'].replace('{name}', 'β') });
  await box.fill('85');
  await box.press('Enter');
  await expect(note).toHaveCount(0);
  await expect(page.getByTestId('euler-near')).toBeVisible();
});

test('the classical order locks at 0°, in Russian', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=euler&lang=ru&eorder=ZXZ&eb=0');
  await expect(page.getByTestId('euler-lock')).toContainText(ru['euler.lock.title']);
  await expect(page.getByTestId('euler-readback')).toContainText('γ полагается равным 0');
  await expect(page.getByTestId('euler-slerp')).toHaveText(ru['euler.slerp.note']);
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('a bad value in the link is named in the page’s language and changes nothing else', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=euler&lang=ru&eorder=QQQ&eb=45');
  const notice = page.getByRole('status').filter({ hasText: 'eorder' });
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('ZYX');
  await expect(page.getByRole('button', { name: ru['euler.order.ZYX'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expectRotation(
    page,
    fromEuler({
      order: 'ZYX',
      frame: 'intrinsic',
      angles: [degToRad(30), degToRad(45), degToRad(20)],
    }),
  );
});

test('the sweep plays β and stops where it is', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=euler&lang=en');
  const before = await readQuat(page.getByTestId('readout-rotation'));
  await page.getByRole('button', { name: en['euler.sweep.play'] }).click();
  await expect
    .poll(async () => (await readQuat(page.getByTestId('readout-rotation'))).w)
    .not.toBe(before.w);
  await page.getByRole('button', { name: en['euler.sweep.pause'] }).click();
  await expect(page).toHaveURL(/[?&]eb=/);
  await expect(page.locator('body')).not.toContainText('NaN');
});
