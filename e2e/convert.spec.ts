import { Euler, Matrix3, Matrix4, Quaternion } from 'three';
import { translate } from '../src/i18n';
import { allMessages } from '../tests/messages';
import { expect, gotoApp, test } from './fixtures';
import { readQuat } from './readouts';

const { en, ru } = await allMessages();

// The expected rotations come from three.js, not from the page's own core.
const DEG = Math.PI / 180;

/** A quaternion w-first, from three's x, y, z, w. */
const wFirst = (q: Quaternion) => ({ w: q.w, x: q.x, y: q.y, z: q.z });

/** The same rotation: equal up to the sign of all four numbers. */
function expectSameRotation(
  shown: { w: number; x: number; y: number; z: number },
  expected: { w: number; x: number; y: number; z: number },
) {
  const sign = Math.sign(
    shown.w * expected.w + shown.x * expected.x + shown.y * expected.y + shown.z * expected.z,
  );
  for (const key of ['w', 'x', 'y', 'z'] as const)
    expect(shown[key], key).toBeCloseTo(sign * expected[key], 12);
}

const box = (page: import('@playwright/test').Page, lang: 'en' | 'ru' = 'en') =>
  page.getByRole('textbox', { name: (lang === 'en' ? en : ru)['convert.box.label'] });

const linkParam = (url: string, name: string) => new URL(url).searchParams.get(name);

test('the issue’s three.js call opens the chapter: the rotation three.js means, in every form', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=convert&lang=en');
  await expect(page.getByTestId('convert-read-as')).toHaveText(en['convert.readAs.library.three']);
  const three = new Quaternion(0.1, 0.2, 0.3, 0.927).normalize();
  expectSameRotation(await readQuat(page.getByTestId('readout-rotation')), wFirst(three));
  // The norm was not 1, and the page says so.
  await expect(page.getByTestId('convert-norm')).toBeVisible();
  // The matrix, row by row, is three's.
  const m = new Matrix3().setFromMatrix4(new Matrix4().makeRotationFromQuaternion(three));
  const e = m.elements; // column-major
  const rows = await page.getByTestId('readout-matrix').locator('.convert-row').allTextContents();
  expect(rows).toHaveLength(3);
  rows.forEach((row, i) => {
    const values = row
      .replace(/[()]/g, '')
      .split(',')
      .map((v) => Number(v.replace('\u2212', '-')));
    for (const [j, v] of values.entries()) {
      expect(v, `row ${i}, column ${j}`).toBeCloseTo(e[3 * j + i] ?? Number.NaN, 4);
    }
  });
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('Eigen’s call takes the same four numbers w first: the same rotation', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=convert&lang=en');
  const before = await readQuat(page.getByTestId('readout-rotation'));
  await box(page).fill('Eigen::Quaterniond q(0.927, 0.1, 0.2, 0.3);');
  await box(page).press('Enter');
  await expect(page.getByTestId('convert-read-as')).toHaveText(en['convert.readAs.library.eigen']);
  expectSameRotation(await readQuat(page.getByTestId('readout-rotation')), before);
  await expect
    .poll(() => linkParam(page.url(), 'paste'))
    .toBe('Eigen::Quaterniond q(0.927, 0.1, 0.2, 0.3);');
});

test('four bare numbers can be read either way: the switch changes the rotation and the link', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=convert&lang=en');
  await box(page).fill('0.1 0.2 0.3 0.927');
  await page.getByRole('button', { name: en['convert.box.read'] }).click();
  const order = page.getByRole('group', { name: en['convert.order.legend'] });
  await expect(order).toBeVisible();
  // Read w first, 0.1 is w: a turn of nearly 180°.
  expectSameRotation(
    await readQuat(page.getByTestId('readout-rotation')),
    wFirst(new Quaternion(0.2, 0.3, 0.927, 0.1).normalize()),
  );
  await order.getByRole('button', { name: en['convert.order.xyzw'] }).click();
  await expect(order.getByRole('button', { name: en['convert.order.xyzw'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  const wLast = wFirst(new Quaternion(0.1, 0.2, 0.3, 0.927).normalize());
  expectSameRotation(await readQuat(page.getByTestId('readout-rotation')), wLast);
  await expect.poll(() => linkParam(page.url(), 'porder')).toBe('xyzw');

  // The link holds it: a reload shows the same reading.
  await page.reload();
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  expectSameRotation(await readQuat(page.getByTestId('readout-rotation')), wLast);
});

test('“as read” says the order it takes four bare numbers in: the one chosen under Conventions', async ({
  page,
}) => {
  for (const [lang, words, order, shown] of [
    ['en', en, 'wxyz', 'w first'],
    ['en', en, 'xyzw', 'w last'],
    ['ru', ru, 'xyzw', 'w последним'],
  ] as const) {
    await gotoApp(page, `?v=1&ch=convert&lang=${lang}&order=${order}`);
    await box(page, lang).fill('0.1 0.2 0.3 0.927');
    await box(page, lang).press('Enter');
    const group = page.getByRole('group', { name: words['convert.order.legend'] });
    await expect(
      group.getByText(words['convert.order.hint'].replace('{order}', shown)),
    ).toBeVisible();
  }
});

test('Euler angles in a named order agree with three.js’s Euler, and the table reads them back', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=convert&lang=en');
  await box(page).fill('euler ZYX intrinsic 30 20 10');
  await box(page).press('Enter');
  // Intrinsic Z, then Y′, then X″: three's Euler(x, y, z, 'ZYX').
  const three = new Quaternion().setFromEuler(new Euler(10 * DEG, 20 * DEG, 30 * DEG, 'ZYX'));
  expectSameRotation(await readQuat(page.getByTestId('readout-rotation')), wFirst(three));
  const row = page.getByTestId('euler-ZYX-intrinsic');
  await expect(row.getByRole('cell').first()).toHaveText(en['convert.frame.intrinsic']);
  await expect(row.getByRole('cell').last()).toHaveText('30.0°, 20.0°, 10.0°');
});

test('at gimbal lock the table says so, and no angle is NaN', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=convert&lang=en');
  await box(page).fill('euler ZYX intrinsic 30 90 10');
  await box(page).press('Enter');
  const cell = page.getByTestId('euler-ZYX-intrinsic').getByRole('cell').last();
  await expect(cell).toHaveAttribute('data-lock', 'true');
  await expect(cell).toContainText(en['convert.euler.lock']);
  await expect(page.locator('body')).not.toContainText('NaN');
});

for (const lang of ['en', 'ru'] as const) {
  test(`a text that is no rotation is refused in ${lang}, and changes nothing`, async ({
    page,
  }) => {
    await gotoApp(page, `?v=1&ch=convert&lang=${lang}`);
    const before = await readQuat(page.getByTestId('readout-rotation'));
    const url = page.url();
    const cases: readonly [string, string][] = [
      ['abc', translate(lang, 'convert.refuse.notNumbers', { fragment: 'abc' })],
      ['1 2 3 4 5', translate(lang, 'convert.refuse.wrongCount.any', { count: '5' })],
      ['matrix 1 0 0 0 1 0', translate(lang, 'convert.refuse.wrongCount.matrix', { count: '6' })],
      ['0 0 0 0', translate(lang, 'convert.refuse.zeroQuaternion')],
    ];
    for (const [text, message] of cases) {
      await box(page, lang).fill(text);
      await box(page, lang).press('Enter');
      await expect(page.getByRole('alert')).toHaveText(message);
      await expect(box(page, lang)).toHaveAttribute('aria-invalid', 'true');
      expect(await readQuat(page.getByTestId('readout-rotation'))).toEqual(before);
      expect(page.url()).toBe(url);
    }
    // A matrix that is not a rotation says by how much, in the page's decimals: its first row
    // has length² 1.21, so it is off by 0.21.
    await box(page, lang).fill('1.1 0 0 0 1 0 0 0 1');
    await box(page, lang).press('Enter');
    const point = (text: string) => (lang === 'ru' ? text.replace('.', ',') : text);
    await expect(page.getByRole('alert')).toHaveText(
      translate(lang, 'convert.refuse.notOrthonormal', {
        error: point('0.21'),
        tolerance: point('0.002'),
      }),
    );
    await expect(page.locator('body')).not.toContainText('NaN');
  });
}

test('a link whose paste is no rotation is named in the notice; the default is shown', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=convert&lang=ru&paste=hello');
  const notice = page.getByRole('status').filter({ hasText: 'paste' });
  await expect(notice).toContainText(ru['url.notRotation']);
  await expect(page.getByTestId('convert-read-as')).toHaveText(ru['convert.readAs.library.three']);
});
