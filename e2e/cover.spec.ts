import AxeBuilder from '@axe-core/playwright';
import { formatNumber, formatQuat } from '../src/components/format';
import {
  beltHomotopy,
  conj,
  degToRad,
  derive,
  fromPolar,
  rotationBallPoint,
  turnQuat,
  Z_AXIS,
} from '../src/quaternion';
import { DEFAULT_M, DEFAULT_THETA } from '../src/state/defaults';
import { allMessages } from '../tests/messages';
import { expect, expectFormulasTypeset, gotoApp, settle, test } from './fixtures';
import { readQuat } from './readouts';

const { en, ru } = await allMessages();

// A fixed state, so that the expected numbers come from the core and not from the page.
const STATE = '?v=1&ch=cover&lang=en&n=0,0,1&phi=60';

test('φ = 180°: the die is back where it started, yet q = −1, and R(q) = R(−q)', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  const preset = page.getByRole('button', { name: en['cover.preset.minusOne'] });
  await preset.focus();
  await preset.press('Enter');
  await expect(page.getByTestId('readout-q').locator('dd')).toHaveText(
    formatQuat(fromPolar(Z_AXIS, Math.PI)),
  );
  await expect(page.getByTestId('readout-backToStart').locator('dd')).toHaveText(
    en['cover.readout.yes'],
  );
  await expect(page.getByTestId('readout-minusOne').locator('dd')).toHaveText(
    en['cover.readout.yes'],
  );
  expect(
    Number(await page.getByTestId('readout-rotationAngle').getAttribute('data-value')),
  ).toBeCloseTo(2 * Math.PI, 12);
  expect(
    Number(await page.getByTestId('readout-matrixDifference').getAttribute('data-value')),
  ).toBeLessThan(1e-15);
  await expect(page.getByTestId('cover-minus-one')).toContainText(
    'The rotation is the same; the quaternion is not.',
  );
  await expect(page.getByRole('note')).toContainText('yet the quaternion is not 1');
});

test('moving φ from the keyboard turns the die by 2φ, counted up to 720°', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=cover&lang=en&n=0,0,1&phi=-95');
  const slider = page.getByRole('slider', { name: en['control.phi'], exact: true });
  await slider.focus();
  for (let i = 0; i < 5; i++) await slider.press('ArrowRight');
  await expect(slider).toHaveValue('-90');
  const shown = await readQuat(page.getByTestId('readout-q'));
  const q = fromPolar(Z_AXIS, degToRad(-90));
  for (const key of ['w', 'x', 'y', 'z'] as const) expect(shown[key]).toBeCloseTo(q[key], 12);
  // φ = −90° is 270° round the circle, and the die has turned 540°.
  await expect(page.getByTestId('readout-phiTurned').locator('dd')).toHaveText('270.0°');
  await expect(page.getByTestId('readout-rotationAngle').locator('dd')).toHaveText('540.0°');
  await expect(page.getByTestId('readout-backToStart').locator('dd')).toHaveText(
    en['cover.readout.no'],
  );
});

test('the answer is revealed, and the formulas are typeset with the drawn matrix', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: en['cover.reveal'] }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Half way round' })).toBeVisible();
  const text = page.getByRole('complementary', { name: en['app.panel'] });
  await expectFormulasTypeset(text);
});

test('the belt and the ball: their choices go in the link and come back from it', async ({
  page,
}) => {
  await gotoApp(page, STATE);
  await page.getByRole('button', { name: en['cover.view.ball'] }).click();
  await expect(page).toHaveURL(/[?&]cview=ball(&|$)/);
  const shrink = page.getByRole('textbox', { name: en['cover.shrink.input'] });
  await shrink.fill('0.25');
  await shrink.press('Enter');
  await expect(page).toHaveURL(/[?&]shrink=0\.25(&|$)/);
  await expect(page.getByTestId('readout-s').locator('dd')).toHaveText(formatNumber(0.75, 2));
  // The point of the ball is the core's, for the cross-section s = 0.75 at t = φ.
  const d = derive({ n: Z_AXIS, phi: degToRad(60), m: DEFAULT_M, theta: DEFAULT_THETA });
  const g = conj(d.qFrame.rotation);
  const point = rotationBallPoint(turnQuat(g, beltHomotopy(0.75, degToRad(60))));
  await expect(page.getByTestId('readout-ballPoint').locator('dd')).toHaveText(
    `(${formatNumber(point.x)}, ${formatNumber(point.y)}, ${formatNumber(point.z)})`,
  );

  await page.getByRole('button', { name: en['cover.view.belt'] }).click();
  await page.getByRole('button', { name: en['cover.turn.half'] }).click();
  await expect(page).toHaveURL(/[?&]cview=belt(&|$)/);
  await expect(page).toHaveURL(/[?&]c360=1(&|$)/);
  // Turning only 360°, the belt's time is φ/2.
  await expect(page.getByTestId('readout-t').locator('dd')).toHaveText('30.0°');

  const link = page.url();
  await page.goto('about:blank');
  await gotoApp(page, `./${link.slice(link.indexOf('?'))}`);
  await expect(page.getByRole('button', { name: en['cover.view.belt'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(page.getByRole('button', { name: en['cover.turn.half'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(page.getByTestId('readout-t').locator('dd')).toHaveText('30.0°');
  await page.getByRole('button', { name: en['cover.view.ball'] }).click();
  await expect(page.getByTestId('readout-s').locator('dd')).toHaveText(formatNumber(0.75, 2));
  // A 360° path shrunk is not a loop any more, and the page says so.
  await expect(page.getByTestId('cover-loop-open')).toContainText('does not close');
});

test('the shrink plays in the ball without touching the link, and the pause writes it', async ({
  page,
}) => {
  await gotoApp(page, `${STATE}&cview=ball`);
  const s = page.getByTestId('readout-s');
  await expect(s).toHaveAttribute('data-value', '1');
  await page.getByRole('button', { name: en['cover.shrink.play'] }).click();
  const pause = page.getByRole('button', { name: en['cover.shrink.pause'] });
  await expect(pause).toHaveAttribute('aria-pressed', 'true');
  // The cross-section s = 1 − shrink moves while it plays, and the link is not written.
  await expect.poll(async () => Number(await s.getAttribute('data-value'))).toBeLessThan(0.9);
  expect(new URL(page.url()).searchParams.get('shrink')).toBeNull();
  await pause.click();
  await expect(page.getByRole('button', { name: en['cover.shrink.play'] })).toHaveAttribute(
    'aria-pressed',
    'false',
  );
  await expect.poll(() => new URL(page.url()).searchParams.get('shrink')).not.toBeNull();
  const shrink = Number(new URL(page.url()).searchParams.get('shrink'));
  expect(shrink).toBeGreaterThan(0);
  expect(shrink).toBeLessThanOrEqual(1);
  // Paused, it stands where it was: the readout and the link agree.
  await expect(s.locator('dd')).toHaveText(formatNumber(1 - shrink, 2));
  const link = page.url();
  await page.goto('about:blank');
  await gotoApp(page, `./${link.slice(link.indexOf('?'))}`);
  await expect(page.getByTestId('readout-s').locator('dd')).toHaveText(formatNumber(1 - shrink, 2));
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('with reduced motion, playing the shrink jumps to the point and back', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await gotoApp(page, `${STATE}&cview=ball`);
  const play = page.getByRole('button', { name: en['cover.shrink.play'] });
  await play.click();
  await expect(page).toHaveURL(/[?&]shrink=1(&|$)/);
  await expect(page.getByTestId('readout-s')).toHaveAttribute('data-value', '0');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await play.click();
  await expect(page.getByTestId('readout-s')).toHaveAttribute('data-value', '1');
});

test('a bad shrink in the link is refused with a message, and the rest still opens', async ({
  page,
}) => {
  await gotoApp(page, `${STATE}&cview=ball&shrink=2`);
  await expect(page.getByTestId('readout-s').locator('dd')).toHaveText(formatNumber(1, 2));
  // Refused, the shrink keeps its default (s = 1), and the notice says why.
  await expect(
    page.getByText(en['url.outOfRange'].replace('{min}', '0').replace('{max}', '1'), {
      exact: false,
    }),
  ).toBeVisible();
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('in Russian: the same numbers with a decimal comma, and the plain sentence', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=cover&lang=ru&n=0,0,1&phi=180');
  await expect(page.getByTestId('readout-q').locator('dd')).toHaveText(
    formatQuat(fromPolar(Z_AXIS, Math.PI), 4, 'ru'),
  );
  await expect(page.getByTestId('readout-backToStart').locator('dd')).toHaveText(
    ru['cover.readout.yes'],
  );
  await expect(page.getByTestId('cover-minus-one')).toContainText(
    'Поворот тот же, а кватернион другой.',
  );
  await expect(page.getByTestId('readout-rotationAngle').locator('dd')).toHaveText('360,0°');
});

for (const lang of ['en', 'ru'] as const) {
  for (const view of ['die', 'ball', 'belt'] as const) {
    test(`the chapter passes axe: ${view} (${lang})`, async ({ page }) => {
      test.slow(); // axe over the whole panel, on a shared machine
      await gotoApp(page, `?v=1&ch=cover&lang=${lang}&n=0,0,1&phi=60&cview=${view}`);
      const results = await new AxeBuilder({ page }).include('main').analyze();
      expect(results.violations).toEqual([]);
    });
  }
}

test('the die looks as it did (φ = 60°, paused)', async ({ page }) => {
  await gotoApp(page, STATE);
  await settle(page);
  await expect(page).toHaveScreenshot('cover-die.png');
});

test('the belt half way looks as it did: one full twist (φ = 180°, paused)', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=cover&lang=en&n=0,0,1&phi=180&cview=belt');
  await settle(page);
  await expect(page).toHaveScreenshot('cover-belt.png');
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 } });

  for (const lang of ['en', 'ru'] as const) {
    test(`nothing overflows sideways and axe passes (${lang})`, async ({ page }) => {
      await gotoApp(page, `?v=1&ch=cover&lang=${lang}&n=0,0,1&phi=60&cview=belt`);
      const overflow = await page.evaluate(
        () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
      );
      expect(overflow).toBeLessThanOrEqual(0);
      const results = await new AxeBuilder({ page }).include('main').analyze();
      expect(results.violations).toEqual([]);
    });
  }

  test('the ball on a phone looks as it did (paused)', async ({ page }) => {
    await gotoApp(page, '?v=1&ch=cover&lang=en&n=0,0,1&phi=120&cview=ball&shrink=0.3');
    await settle(page);
    await expect(page).toHaveScreenshot('cover-ball-phone.png');
  });
});
