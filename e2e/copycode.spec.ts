import { expect, gotoApp, test } from './fixtures';

// "Copy as code": a closed disclosure under a chapter's readouts; the library chosen in one
// chapter holds in the next; the code carries the numbers of the link's state; where the
// clipboard is refused (a sandboxed frame) the page says how to copy by hand.
const STATE = 'v=1&ch=left&phi=40&n=-1,1,1&theta=60&m=1,2,3';

const TEXTS = {
  en: {
    summary: 'Copy as code',
    copy: 'Copy',
    copied: 'Copied',
    refused: 'The browser does not allow copying here. The code is selected',
    rotation: 'Rotation q p q⁻¹',
    chapters: 'Chapters',
  },
  ru: {
    summary: 'Скопировать как код',
    copy: 'Скопировать',
    copied: 'Скопировано',
    refused: 'Браузер не разрешает копировать здесь. Код выделен',
    rotation: 'Поворот q p q⁻¹',
    chapters: 'Главы',
  },
} as const;

/** q = cos φ + n sin φ and p = cos θ + m sin θ of STATE, in gl-matrix's order x, y, z, w. */
function expectedXyzw() {
  const polar = (axis: readonly number[], deg: number) => {
    const r = Math.hypot(...axis);
    const a = (deg * Math.PI) / 180;
    return [...axis.map((c) => (c / r) * Math.sin(a)), Math.cos(a)];
  };
  return { q: polar([-1, 1, 1], 40), p: polar([1, 2, 3], 60) };
}

/** The four numbers of `quat.fromValues(…)` for `name` in a gl-matrix snippet. */
function fromValues(code: string, name: string): number[] {
  const match = code.match(new RegExp(`const ${name} = quat\\.fromValues\\(([^)]*)\\);`));
  return (match?.[1] ?? '').split(',').map(Number);
}

for (const lang of ['en', 'ru'] as const) {
  const say = TEXTS[lang];

  test(`copies gl-matrix code with the current numbers, and the choice holds (${lang})`, async ({
    page,
    context,
  }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await gotoApp(page, `?${STATE}&lang=${lang}`);
    const summary = page.getByText(say.summary, { exact: true });
    // Keyboard reachable: the summary takes focus and opens with Enter.
    await summary.focus();
    await page.keyboard.press('Enter');
    const glMatrix = page.getByRole('button', { name: 'gl-matrix', exact: true });
    await glMatrix.click();
    await expect(glMatrix).toHaveAttribute('aria-pressed', 'true');
    await page.getByRole('button', { name: say.copy, exact: true }).click();
    await expect(page.getByRole('button', { name: say.copied, exact: true })).toBeVisible();

    const code = await page.evaluate(() => navigator.clipboard.readText());
    expect(code).toContain("import { quat, vec3 } from 'gl-matrix';");
    expect(code).toContain('const qp = quat.multiply(quat.create(), q, p);');
    const { q, p } = expectedXyzw();
    const closeTo = (got: number[], want: number[]) => {
      expect(got).toHaveLength(4);
      for (const [i, x] of got.entries()) {
        expect(Math.abs(x - (want[i] ?? Number.NaN))).toBeLessThan(1e-12);
      }
    };
    closeTo(fromValues(code, 'q'), q);
    closeTo(fromValues(code, 'p'), p);

    // Another chapter opens with the same library chosen.
    await page
      .getByRole('navigation', { name: say.chapters, exact: true })
      .getByRole('button', { name: say.rotation })
      .click();
    await page.getByText(say.summary, { exact: true }).click();
    await expect(page.getByRole('button', { name: 'gl-matrix', exact: true })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await expect(page.getByTestId('snippet-gl-matrix')).toContainText('vec3.transformQuat');
  });

  test(`says how to copy by hand where the clipboard is refused (${lang})`, async ({ page }) => {
    // As in a sandboxed iframe without clipboard-write: every write is refused.
    await page.addInitScript(() => {
      navigator.clipboard.writeText = () =>
        Promise.reject(new DOMException('Write permission denied.', 'NotAllowedError'));
    });
    await gotoApp(page, `?${STATE}&lang=${lang}`);
    await page.getByText(say.summary, { exact: true }).click();
    const copy = page.getByRole('button', { name: say.copy, exact: true });
    await copy.click();
    await expect(page.getByRole('status').filter({ hasText: say.refused })).toBeVisible();
    await expect(copy).toBeVisible();
    // The code is selected, ready for Ctrl+C.
    const selected = await page.evaluate(() => window.getSelection()?.toString() ?? '');
    expect(selected).toContain('const qp = ');
  });
}
