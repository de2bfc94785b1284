import type { Locator, Page } from '@playwright/test';
import { formatNumber } from '../src/components/format';
import {
  degToRad,
  fromPolar,
  fromVector,
  normalizeVec3,
  partialFrameRotation,
  type Quat,
  specialFrame,
  turnQuat,
  vec3,
} from '../src/quaternion';
import { expect, expectFormulasTypeset, gotoApp, settle, test } from './fixtures';

/** The frame buttons (a chapter's text may also hold a glossary term named q-frame). */
const frameSwitch = (page: import('@playwright/test').Page) =>
  page.getByRole('group', { name: 'Frame', exact: true });

// A fixed state, so that the expected numbers come from the core and not from the page.
const N = normalizeVec3(vec3(-1, 1, 1));
const M = normalizeVec3(vec3(1, 2, 3));
const Q = fromPolar(N, degToRad(40));
const P = fromPolar(M, degToRad(60));
const STATE = '?v=1&ch=frames&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3';
const Q_FRAME = specialFrame(fromVector(N), fromVector(M));
const P_FRAME = specialFrame(fromVector(M), fromVector(N));

/** q, p as the table should show them after `made` turns of `frame`. */
function expected(frame: typeof Q_FRAME, made: number): { q: Quat; p: Quat } {
  const r = partialFrameRotation(frame, made);
  return { q: turnQuat(r, Q), p: turnQuat(r, P) };
}

const cell = (page: Page, id: string) => page.getByTestId(`cell-${id}`);

/** A table cell shows the core's number to 4 decimals, and says whether it is zero. */
async function expectCell(locator: Locator, value: number, zero: boolean) {
  await expect(locator).toHaveAttribute('data-zero', String(zero));
  await expect(locator).toContainText(formatNumber(value));
  expect(Number(await locator.getAttribute('data-value'))).toBeCloseTo(value, 9);
}

test('stepping forward three times shows q’s x and y and p’s x as zeros', async ({ page }) => {
  await gotoApp(page, STATE);
  const status = page.getByTestId('frames-status');
  await expect(status).toHaveText(/no turn made/);
  const forward = page.getByRole('button', { name: 'Step forward' });
  await forward.focus();
  for (let made = 1; made <= 3; made++) {
    await page.keyboard.press('Enter');
    const { q, p } = expected(Q_FRAME, made);
    await expectCell(cell(page, 'q-x'), q.x, true);
    await expectCell(cell(page, 'q-y'), q.y, made >= 2);
    await expectCell(cell(page, 'p-x'), p.x, made === 3);
  }
  const { q, p } = expected(Q_FRAME, 3);
  await expectCell(cell(page, 'q-z'), q.z, false);
  await expectCell(cell(page, 'p-y'), p.y, false);
  await expectCell(cell(page, 'q-w'), Q.w, false);
  await expect(status).toHaveText('q-frame: all three turns made.');
  await expect(frameSwitch(page).getByRole('button', { name: 'q-frame' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(page.getByTestId('frames-turn-3')).toContainText('Turn 3: about z');
});

test('stepping back undoes the turns one at a time, back to the world', async ({ page }) => {
  await gotoApp(page, `${STATE}&frame=q&step=3`);
  const back = page.getByRole('button', { name: 'Step back' });
  await back.focus();
  await page.keyboard.press('Enter');
  const two = expected(Q_FRAME, 2);
  await expectCell(cell(page, 'p-x'), two.p.x, false);
  await expectCell(cell(page, 'q-y'), two.q.y, true);
  await expect(page.getByTestId('frames-status')).toHaveText(/Turn 2 of 3 made/);
  await page.keyboard.press('Enter');
  await page.keyboard.press('Enter');
  await expectCell(cell(page, 'q-x'), Q.x, false);
  await expectCell(cell(page, 'p-x'), P.x, false);
  await expect(frameSwitch(page).getByRole('button', { name: 'World' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
});

test('playing the turns walks through all three, pausing between them', async ({ page }) => {
  await gotoApp(page, STATE);
  const play = page.getByRole('button', { name: 'Play the turns' });
  await play.focus();
  await page.keyboard.press('Enter');
  const status = page.getByTestId('frames-status');
  await expect(status).toHaveText(/Turn 1 of 3 made/);
  await expect(status).toHaveText(/Turn 2 of 3 made/, { timeout: 5_000 });
  await expect(status).toHaveText('q-frame: all three turns made.', { timeout: 5_000 });
  await expect(page.getByRole('button', { name: 'Play the turns' })).toHaveAttribute(
    'aria-pressed',
    'false',
  );
  await expectCell(cell(page, 'p-x'), 0, true);
});

test('the p-frame puts p on the z-axis and q’s x-component to zero', async ({ page }) => {
  await gotoApp(page, STATE);
  const pFrame = frameSwitch(page).getByRole('button', { name: 'p-frame' });
  await pFrame.focus();
  await page.keyboard.press('Space');
  await expect(pFrame).toHaveAttribute('aria-pressed', 'true');
  const r = partialFrameRotation(P_FRAME, 3);
  await expectCell(cell(page, 'p-x'), 0, true);
  await expectCell(cell(page, 'p-y'), 0, true);
  await expectCell(cell(page, 'q-x'), turnQuat(r, Q).x, true);
  await expectCell(cell(page, 'q-y'), turnQuat(r, Q).y, false);
});

test('q = 1 is said in words, and the frame is still defined', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=frames&lang=en&phi=0&n=-1,1,1&theta=60&m=1,2,3&frame=q&step=3');
  await expect(page.getByTestId('frames-first-one')).toContainText('every axis is an axis of q');
  await expectCell(cell(page, 'p-x'), 0, true);
  await expect(cell(page, 'p-y')).not.toContainText('NaN');
});

test('the chapter reads in Russian', async ({ page }) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: 'Русский' }).click();
  await expect(page.getByRole('button', { name: 'Шаг вперёд' })).toBeVisible();
  await expect(page.getByRole('heading', { level: 2 })).toContainText('Специальные системы');
});

test('looks the same after two turns', async ({ page }) => {
  await gotoApp(page, `${STATE}&frame=q&step=2`);
  await expectFormulasTypeset(page.getByRole('main'));
  await page.evaluate(() => document.fonts.ready);
  await settle(page);
  await expect(page).toHaveScreenshot('frames.png');
});
