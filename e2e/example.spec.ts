import { formatDegrees } from '../src/components/format';
import { degToRad, fromPolar, fromVector, mul, normalizeVec3, vec3 } from '../src/quaternion';
import { chapterFigure, expect, expectFormulasTypeset, gotoApp, test } from './fixtures';

const M = '\u2212';

test('the example shows the numbers of DESIGN.md to 6 decimals', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=example&lang=en');
  await expect(page.getByTestId('example-pq')).toHaveText(
    `${M}0.579991 ${M} 0.053589i ${M} 0.397173j + 0.709219k`,
  );
  await expect(page.getByTestId('example-result')).toHaveText(
    `${M}0.933245i ${M} 0.176878j + 0.312678k`,
  );
  await expect(page.getByTestId('example-conjugated')).toHaveText(
    `${M}0.734877i + 0.616596j ${M} 0.282428k`,
  );
  await expect(page.getByTestId('example-q')).toHaveText(
    `0.342020 ${M} 0.542532i + 0.542532j + 0.542532k`,
  );
  await expect(page.getByRole('note')).toContainText('rotates by 140°, not 70°');
  await expect(page.getByRole('note')).toContainText(`q⁻¹ p q turns by ${M}140°`);
});

test('switching to φ = 35° from the keyboard recomputes every step', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=example&lang=en');
  const article = page.getByRole('radio', { name: 'φ = 70°, as in the article (a 140° rotation)' });
  await article.focus();
  await article.press('ArrowDown');
  await expect(
    page.getByRole('radio', { name: 'φ = 35°: the 70° rotation that was meant' }),
  ).toBeChecked();
  // Computed here from the definitions, not read from the page.
  const p = fromVector(normalizeVec3(vec3(1, 2, 3)));
  const q = fromPolar(vec3(-1, 1, 1), degToRad(35));
  const pq = mul(p, q);
  const shown =
    (await page.getByTestId('example-pq').getAttribute('data-quat'))?.split(',').map(Number) ?? [];
  for (const [i, key] of (['w', 'x', 'y', 'z'] as const).entries())
    expect(shown[i]).toBeCloseTo(pq[key], 14);
  await expect(page.getByTestId('example-pq')).not.toContainText('0.579991');
  await expect(page.getByTestId('example-q')).toHaveText(
    `0.819152 ${M} 0.331155i + 0.331155j + 0.331155k`,
  );
  await expect(
    page.getByText(`q⁻¹ p q turned p by ${formatDegrees(degToRad(-70))} about n`),
  ).toBeVisible();
  await expect(page.getByRole('note')).toContainText('the turn the problem asked for');
});

test('the send button opens the rotation chapter with the example’s q and p', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=example&lang=en');
  await page.getByRole('button', { name: 'Open this rotation in 3D' }).click();
  await expect(page).toHaveURL(/[?&]ch=rotation(&|$)/);
  await expect(page).toHaveURL(/[?&]phi=70(&|$)/);
  await expect(page).toHaveURL(/[?&]theta=90(&|$)/);
  await expect(page).toHaveURL(/[?&]n=-0\.57735,0\.57735,0\.57735(&|$)/);
});

test('the send button carries the meant φ = 35° too', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=example&lang=en');
  await page.getByRole('radio', { name: 'φ = 35°: the 70° rotation that was meant' }).check();
  await page.getByRole('button', { name: 'Open this rotation in 3D' }).click();
  await expect(page).toHaveURL(/[?&]ch=rotation(&|$)/);
  await expect(page).toHaveURL(/[?&]phi=35(&|$)/);
});

test('the example is in Russian after switching language', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=example&lang=ru');
  await expect(page.getByRole('button', { name: 'Открыть этот поворот в 3D' })).toBeVisible();
  await expect(page.getByRole('note')).toContainText('поворачивает на 140°, а не на 70°');
});

test('the steps look as they should', async ({ page }) => {
  await gotoApp(page, '?v=1&ch=example&lang=en');
  const figure = chapterFigure(page, 'Worked example');
  await expect(figure.getByRole('listitem').nth(4)).toContainText('0.579991');
  // KaTeX loads lazily: wait until no formula is left as TeX source.
  await expectFormulasTypeset(figure);
  await expect(figure).toHaveScreenshot('example.png');
});
