import AxeBuilder from '@axe-core/playwright';
import * as glMatrix from 'gl-matrix';
import { Quaternion, Vector3 } from 'three';
import { allMessages } from '../tests/messages';
import { expect, gotoApp, test } from './fixtures';
import { readQuat } from './readouts';

const { en, ru } = await allMessages();

// Expectations come from three.js and gl-matrix, or by hand, never from the page's own core.
const linkParam = (url: string, name: string) => new URL(url).searchParams.get(name);

/** The header's conventions disclosure, by the name its summary gives. */
const conventionsButton = (page: import('@playwright/test').Page, lang: 'en' | 'ru' = 'en') =>
  page.locator('summary').filter({ hasText: (lang === 'en' ? en : ru)['conv.title'] });

const panel = (page: import('@playwright/test').Page) => page.getByTestId('conventions-panel');

/** Numbers read back from a readout's text, in the page's language. */
function numbersIn(text: string, lang: 'en' | 'ru'): number[] {
  const inner = text.slice(text.lastIndexOf('(') + 1, text.lastIndexOf(')'));
  return inner
    .split(lang === 'ru' ? '; ' : ', ')
    .map((part) => Number(part.replace('\u2212', '-').replace(',', '.')));
}

test('the done-when: three.js’s numbers, then w first and JPL, and gl-matrix code that turns the same', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=convert&lang=en');
  await conventionsButton(page).click();
  await expect(panel(page)).toBeVisible();
  await panel(page).getByRole('button', { name: en['conv.order.wxyz'] }).click();
  await panel(page).getByRole('button', { name: en['conv.product.jpl'] }).click();
  await expect(panel(page).getByRole('button', { name: en['conv.product.jpl'] })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  // The check: under JPL, i ⊗ j = −k, which is (0, 0, 0, −1) w first.
  await expect(page.getByTestId('conventions-ij')).toHaveText(/i ⊗ j = −k.*\(0, 0, 0, −1\)/);
  await page.keyboard.press('Escape');
  await expect(panel(page)).toBeHidden();
  await expect(conventionsButton(page)).toBeFocused();

  // The link carries the choice (written when the state settles).
  await expect.poll(() => linkParam(page.url(), 'product')).toBe('jpl');
  expect(linkParam(page.url(), 'order')).toBeNull();

  // The same four numbers, read in JPL, turn vectors by three's inverse: the page says so and
  // shows the numbers as read beside the turn every library takes.
  const three = new Quaternion(0.1, 0.2, 0.3, 0.927).normalize();
  const inverse = three.clone().invert();
  await expect(page.getByTestId('convert-meaning')).toHaveText(en['convert.meaning.jpl']);
  const read = await readQuat(page.getByTestId('readout-read'));
  expect(read.w).toBeCloseTo(three.w, 12);
  expect(read.x).toBeCloseTo(three.x, 12);
  const shown = await readQuat(page.getByTestId('readout-rotation'));
  const sign = Math.sign(shown.w * inverse.w);
  expect(shown.x * sign).toBeCloseTo(inverse.x, 12);
  expect(shown.y * sign).toBeCloseTo(inverse.y, 12);
  expect(shown.z * sign).toBeCloseTo(inverse.z, 12);

  // The gl-matrix code on the page, run here against gl-matrix itself, turns a vector as JPL's
  // q ⊗ v ⊗ q⁻¹ does: three.js's applyQuaternion by the inverse.
  const code = await page.getByTestId('snippet-gl-matrix').locator('code').textContent();
  const body = (code ?? '').replace(
    /^import \{([^}]*)\} from '([^']+)';$/gm,
    (_l, names: string) => `const {${names}} = gl;`,
  );
  glMatrix.glMatrix.setMatrixArrayType(Array);
  const q = new Function('gl', `${body}\nreturn q;`)(glMatrix) as number[];
  const v: [number, number, number] = [0.3, -0.7, 0.2];
  const turned = glMatrix.vec3.transformQuat(glMatrix.vec3.create(), v, q);
  const want = new Vector3(...v).applyQuaternion(inverse);
  expect(turned[0]).toBeCloseTo(want.x, 10);
  expect(turned[1]).toBeCloseTo(want.y, 10);
  expect(turned[2]).toBeCloseTo(want.z, 10);
  await expect(page.locator('body')).not.toContainText('NaN');
});

test('w last writes every quaternion as a labelled tuple, in Russian with semicolons', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=left&lang=ru&order=xyzw');
  const readout = page.getByTestId('readout-qp');
  const text = (await readout.locator('dd').textContent()) ?? '';
  expect(text.startsWith('(x, y, z, w) = (')).toBe(true);
  const q = await readQuat(readout);
  const numbers = numbersIn(text, 'ru');
  expect(numbers).toHaveLength(4);
  [q.x, q.y, q.z, q.w].forEach((value, i) => {
    expect(numbers[i]).toBeCloseTo(value, 4);
  });
  // Back to w first: the sum, as before.
  await conventionsButton(page, 'ru').click();
  await panel(page).getByRole('button', { name: ru['conv.order.wxyz'] }).click();
  await expect(readout.locator('dd')).toHaveText(/^−?\d,\d{4} [+−] \d,\d{4}i/);
  await expect.poll(() => linkParam(page.url(), 'order')).toBeNull();
});

test('JPL names each product as JPL writes it, in the scene’s labels too, and a lock leaves it free', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=left&lang=en&product=jpl&lock=1');
  await expect(page.getByTestId('readout-qp').locator('dt')).toHaveText('p ⊗ q');
  // The product's label in the scene says the same.
  await expect(page.locator('.scene-label').filter({ hasText: /^p ⊗ q$/ })).toHaveCount(1);
  await expect(page.locator('.scene-label').filter({ hasText: /^qp$/ })).toHaveCount(0);
  await expect(page.getByTestId('convention-note')).toContainText(en['conv.note.jpl']);
  // The chosen convention is the reader's: the lock of a slide does not hold it.
  await conventionsButton(page).click();
  await panel(page).getByRole('button', { name: en['conv.product.hamilton'] }).click();
  await expect(page.getByTestId('readout-qp').locator('dt')).toHaveText('qp');
  await expect(page.locator('.scene-label').filter({ hasText: /^qp$/ })).toHaveCount(1);
  await expect(page.getByTestId('convention-note')).toHaveCount(0);
  await expect.poll(() => linkParam(page.url(), 'product')).toBeNull();
});

test('the rotation check: x turned 90° about z is y actively, −y passively', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=left&lang=en&sense=passive');
  await conventionsButton(page).click();
  await expect(page.getByTestId('conventions-turn')).toContainText('becomes (0, −1, 0)');
  await panel(page).getByRole('button', { name: en['conv.sense.active'] }).click();
  await expect(page.getByTestId('conventions-turn')).toContainText('becomes (0, 1, 0)');
  // A click outside closes the panel.
  await page.getByRole('heading', { level: 1 }).click();
  await expect(panel(page)).toBeHidden();
});

test('a convention the link misspells is named in its notice, and the rest applies', async ({
  page,
}) => {
  await gotoApp(page, '?v=1&ch=left&lang=en&product=hamiltonian&order=xyzw');
  const notice = page.getByRole('status').filter({ hasText: 'product' });
  await expect(notice).toContainText('hamilton, jpl');
  await expect(page.getByTestId('readout-qp')).toHaveAttribute('data-order', 'xyzw');
  await expect(page.getByTestId('readout-qp').locator('dt')).toHaveText('qp');
});

for (const theme of ['dark', 'light'] as const) {
  test(`axe finds nothing serious in the open conventions panel (${theme}, ru)`, async ({
    page,
  }) => {
    await gotoApp(page, `?v=1&ch=convert&lang=ru&theme=${theme}&product=jpl&sense=passive`);
    await conventionsButton(page, 'ru').click();
    await expect(panel(page)).toBeVisible();
    const results = await new AxeBuilder({ page })
      .include('.conventions-menu')
      .include('.readout-section')
      .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'])
      .analyze();
    const serious = results.violations
      .filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
    expect(serious).toEqual([]);
  });
}

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  test('the header keeps one row in English: the conventions are in the panel instead', async ({
    page,
  }) => {
    await gotoApp(page, '?v=1&ch=left&lang=en');
    const header = page.getByRole('banner');
    await expect(header.locator('summary')).toHaveCount(1); // Share's only
    const share = await header.getByText(en['share.menu'], { exact: true }).boundingBox();
    const english = await header.getByRole('button', { name: 'English' }).boundingBox();
    expect(Math.abs((share?.y ?? 0) - (english?.y ?? 1e9))).toBeLessThan(4);
    await page.getByRole('button', { name: en['app.showControls'] }).tap();
    await expect(conventionsButton(page)).toContainText(
      en['conv.summary']
        .replace('{order}', en['conv.order.short.wxyz'])
        .replace('{product}', en['conv.product.short.hamilton'])
        .replace('{sense}', en['conv.sense.short.active']),
    );
  });

  for (const query of [
    'ch=rotation&lang=ru&sense=passive&product=jpl&order=xyzw',
    'ch=convert&lang=ru&sense=passive&order=xyzw',
  ])
    test(`the panel fits the screen, a tap opens and closes it, nothing overflows: ${query}`, async ({
      page,
    }) => {
      await gotoApp(page, `?v=1&${query}`);
      await page.getByRole('button', { name: ru['app.showControls'] }).tap();
      await conventionsButton(page, 'ru').scrollIntoViewIfNeeded();
      await conventionsButton(page, 'ru').tap();
      await expect(panel(page)).toBeVisible();
      const box = await panel(page).boundingBox();
      expect(box?.x ?? -1).toBeGreaterThanOrEqual(0);
      expect((box?.x ?? 0) + (box?.width ?? 1e9)).toBeLessThanOrEqual(390);
      const overflow = await page.evaluate(
        () => document.documentElement.scrollWidth - window.innerWidth,
      );
      expect(overflow).toBeLessThanOrEqual(0);
      await conventionsButton(page, 'ru').tap();
      await expect(panel(page)).toBeHidden();
    });
});
