import { registry } from '../src/chapters/registry';
import { expect, gotoApp, test } from './fixtures';

const STATE = 'v=1&ch=left&lang=en&phi=40&n=0,0,1&theta=90&m=1,0,0';

// The host page is served by a route; a service worker of the app (same origin) would take the
// navigation itself, past the route. Offline behaviour has its own test (offline.spec.ts).
test.use({ serviceWorkers: 'block' });

/** A slide-like host page, taller than the window, with the explorer in an iframe. */
function hostPage(src: string): string {
  return `<!doctype html><html><head><link rel="icon" href="data:,"></head><body style="margin:0">
    <h1>Lecture 3</h1>
    <iframe id="figure" src="${src}" width="800" height="450" style="border:0" title="Quaternion Geometry"></iframe>
    <div style="height:3000px">more slides</div></body></html>`;
}

test('the embed dialog builds a snippet that shows just the figure, locked, in a host page', async ({
  page,
  baseURL,
}) => {
  await page.goto(`${baseURL}?${STATE}`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await page.getByText('Share', { exact: true }).click();
  await page.getByRole('button', { name: 'Embed…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Embed this figure' });
  await dialog.getByLabel('Lock the parameters').check();
  const snippet = await dialog
    .getByRole('textbox', { name: 'HTML to paste into a slide or a page' })
    .inputValue();
  expect(snippet).toMatch(/^<iframe src="[^"]+embed=1/);
  expect(snippet).toContain('lock=1');
  const src = (snippet.match(/src="([^"]+)"/)?.[1] ?? '').replace(/&amp;/g, '&');

  // The host page is served from the same test server's origin so no third-party request is made.
  await page.route(`${baseURL}host.html`, (route) =>
    route.fulfill({ contentType: 'text/html', body: hostPage(src) }),
  );
  await page.goto(`${baseURL}host.html`);
  const frame = page.frameLocator('#figure');
  await expect(frame.locator('html')).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  await expect(frame.locator('canvas')).toBeVisible();
  await expect(frame.getByRole('navigation')).toHaveCount(0);
  await expect(frame.getByRole('slider', { name: 'Quaternion angle φ of q' })).toBeDisabled();

  // The wheel over the figure scrolls the slide, not the figure.
  await page.mouse.move(400, 300);
  await page.mouse.wheel(0, 600);
  await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(100);
});

test('the Embed dialog closes the Share menu, gives a responsive snippet and previews it', async ({
  page,
  baseURL,
}) => {
  await page.goto(`${baseURL}?${STATE}`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await page.getByText('Share', { exact: true }).click();
  await expect(page.getByRole('button', { name: 'Copy link' })).toBeVisible();
  await page.getByRole('button', { name: 'Embed…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Embed this figure' });
  await expect(dialog).toBeVisible();
  // The menu closed behind the dialog.
  await expect(page.getByRole('button', { name: 'Copy link' })).toBeHidden();

  const snippetBox = dialog.getByRole('textbox', { name: 'HTML to paste into a slide or a page' });
  // As a browser reads the snippet: one iframe, the slide's width at 16:9, the state's address.
  const parsed = async () =>
    page.evaluate(
      (html) => {
        const frame = new DOMParser().parseFromString(html, 'text/html').querySelector('iframe');
        return {
          src: frame?.getAttribute('src') ?? '',
          width: frame?.getAttribute('width') ?? null,
          style: frame?.getAttribute('style') ?? '',
        };
      },
      await snippetBox.inputValue(),
    );
  const responsive = await parsed();
  expect(responsive.width).toBeNull();
  expect(responsive.style).toContain('aspect-ratio:16/9');
  expect(responsive.style).toContain('width:100%');
  expect(new URL(responsive.src).searchParams.get('embed')).toBe('1');
  expect(new URL(responsive.src).searchParams.get('phi')).toBe('40');

  await dialog.getByLabel('Size').selectOption({ label: '800 × 450' });
  expect((await parsed()).width).toBe('800');

  // The preview is the embed itself, drawn, and it follows the options.
  const preview = dialog.frameLocator('iframe');
  await expect(preview.locator('html')).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  await expect(preview.getByRole('slider', { name: 'Quaternion angle φ of q' })).toBeEnabled();
  await dialog.getByLabel('Lock the parameters').check();
  await expect(preview.getByRole('slider', { name: 'Quaternion angle φ of q' })).toBeDisabled({
    timeout: 30_000,
  });
  await dialog.getByRole('button', { name: 'Close' }).click();
  await expect(dialog).toBeHidden();
  // Closed, the preview is gone with its copy of the page.
  await expect(page.locator('dialog iframe')).toHaveCount(0);
});

test('an embed that plays on load starts when its slide is shown, not when it is preloaded', async ({
  page,
  baseURL,
}) => {
  const src = `${baseURL}?${STATE}&embed=1&play=phi`;
  // The figure waits below the fold, as an iframe on a later slide does.
  await page.route(`${baseURL}later.html`, (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><head><link rel="icon" href="data:,"></head><body style="margin:0">
        <div style="height:3000px">this slide</div>
        <iframe id="figure" src="${src}" width="800" height="450" style="border:0" title="Quaternion Geometry"></iframe>
        </body></html>`,
    }),
  );
  await page.goto(`${baseURL}later.html`);
  const frame = page.frameLocator('#figure');
  await expect(frame.locator('html')).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  const slider = frame.getByRole('slider', { name: 'Quaternion angle φ of q' });
  await expect(frame.getByRole('button', { name: 'Pause φ' })).toBeAttached();
  // Sixty frames of the host (a second) pass with the angle still where the link put it.
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        let frames = 0;
        const tick = () => (++frames >= 60 ? resolve() : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }),
  );
  await expect(slider).toHaveValue('40');
  await page.locator('#figure').scrollIntoViewIfNeeded();
  await expect.poll(() => slider.inputValue(), { timeout: 15_000 }).not.toBe('40');
});

test('an embed without controls shows only the figure', async ({ page, baseURL }) => {
  await page.goto(`${baseURL}?${STATE}&embed=1&controls=0`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await expect(page.locator('canvas')).toBeVisible();
  await expect(page.getByRole('slider')).toHaveCount(0);
  const box = await page.locator('canvas').boundingBox();
  const size = page.viewportSize();
  expect(box?.width).toBeGreaterThan((size?.width ?? 0) * 0.95);
});

test('five prepared states in one iframe on a slide, stepped through with a clicker', async ({
  page,
  baseURL,
}) => {
  // Five states across chapters, each with its chapter's own choices, as a lecturer would
  // prepare them; one iframe carries them all.
  const steps = [
    'v=1&ch=left&lang=en&phi=10&n=0,0,1&theta=90&m=1,0,0',
    'v=1&ch=rotation&lang=en&phi=35&n=-1,1,1&theta=90&m=1,2,3&cstep=1',
    'v=1&ch=algebra&lang=en&view=basis&cell=kj&turn=25',
    'v=1&ch=complex&lang=en&z1=1.5,30&z2=2,45&zoom=3&conj=0',
    'v=1&ch=example&lang=en&ex=meant',
  ];
  // The link's own state is the last step's, as a lecturer's last view would leave it.
  const src = `${baseURL}?${steps[4]}&embed=1&lock=1&seq=${encodeURIComponent(steps.join('|'))}`;
  await page.route(`${baseURL}deck.html`, (route) =>
    route.fulfill({ contentType: 'text/html', body: hostPage(src) }),
  );
  await page.goto(`${baseURL}deck.html`);
  const frame = page.frameLocator('#figure');
  await expect(frame.locator('html')).toHaveAttribute('data-ready', 'true', { timeout: 30_000 });
  const title = frame.getByRole('heading', { level: 1 });
  // The clicker sends Page Down to the figure the presenter clicked into.
  await frame.locator('canvas').click({ position: { x: 20, y: 20 } });
  const next = async (chapter: string) => {
    await page.keyboard.press('PageDown');
    await expect(title).toHaveText(chapter);
  };

  // A lecture embed opens on its first step, whatever state its link was made in.
  await expect(title).toHaveText('Left multiplication');
  await expect(frame.getByRole('status', { name: 'Step 1 of 5' })).toHaveText('1 / 5');
  const left = await frame.getByTestId('readout-qp').getAttribute('data-quat');
  const [w] = (left ?? '').split(',').map(Number);
  expect(w).toBeCloseTo(0, 6); // cos 10° cos 90° − sin 10° sin 90° (k·i) has no scalar part

  await next('Rotation q p q⁻¹');
  await expect(frame.getByRole('slider', { name: 'Quaternion angle φ of q' })).toHaveValue('35');
  await expect(frame.getByRole('button', { name: 'Step 1: p q⁻¹' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );

  await next('Algebra');
  await expect(
    frame.getByRole('radio', { name: 'the rotated basis i′, j′, k′ (4.1.7–4.1.10)' }),
  ).toBeChecked();
  await expect(frame.getByTestId('algebra-turned-distance')).toContainText('At 25% of the turn');

  await next('Complex numbers');
  await expect(frame.getByRole('checkbox', { name: 'conjugates z̄₁, z̄₂' })).not.toBeChecked();

  await next('Worked example');
  await expect(
    frame.getByRole('radio', { name: 'φ = 35°: the 70° rotation that was meant' }),
  ).toBeChecked();

  // At the last step Page Down is the deck's: the figure stays where it is, never jumps back.
  await page.keyboard.press('PageDown');
  await expect(frame.getByRole('status', { name: 'Step 5 of 5' })).toHaveText('5 / 5');
  await expect(title).toHaveText('Worked example');

  // Page Up goes back a state; the slide itself never scrolled under the clicker.
  await page.keyboard.press('PageUp');
  await expect(title).toHaveText('Complex numbers');
  expect(await page.evaluate(() => window.scrollY)).toBe(0);
});

test('a locked figure-only embed still plays and pauses from its overlay', async ({ page }) => {
  await page.goto(`./?${STATE}&embed=1&controls=0&lock=1`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  const overlay = page.getByRole('toolbar', { name: 'Play and lecture steps' });
  await page.locator('canvas').hover();
  await overlay.getByRole('button', { name: '▶ Play φ' }).click();
  const pause = overlay.getByRole('button', { name: '❚❚ Pause φ' });
  await expect(pause).toBeVisible();
  // The lock freezes the parameters, not the time: φ moves, and the pause writes where it got to.
  await expect.poll(() => new URL(page.url()).searchParams.get('play')).toBe('phi');
  await pause.click();
  await expect.poll(() => new URL(page.url()).searchParams.get('phi')).not.toBe('40');
  await expect(overlay.getByRole('button', { name: '▶ Play φ' })).toBeVisible();
});

test.describe('an 800 × 450 embed with its controls', () => {
  test.use({ viewport: { width: 800, height: 450 } });
  for (const lang of ['en', 'ru'] as const) {
    test(`fits its panel in every chapter, sliders at a usable width (${lang})`, async ({
      page,
    }) => {
      test.setTimeout(240_000);
      for (const chapter of registry.ids) {
        await gotoApp(page, `?v=1&ch=${chapter}&lang=${lang}&embed=1`);
        const overflow = await page.evaluate(() => {
          const panel = document.querySelector<HTMLElement>('.panel');
          if (!panel) return ['no panel'];
          const box = panel.getBoundingClientRect();
          const out: string[] = [];
          if (panel.scrollWidth > panel.clientWidth + 1)
            out.push(`scrolls sideways by ${panel.scrollWidth - panel.clientWidth}px`);
          for (const el of panel.querySelectorAll<HTMLElement>('input, button, select, textarea')) {
            const r = el.getBoundingClientRect();
            if (r.width === 0 && r.height === 0) continue;
            const name = el.getAttribute('aria-label') ?? el.textContent?.trim() ?? el.id;
            if (r.right > box.right + 1 || r.left < box.left - 1) out.push(`${name} sticks out`);
            if (el.matches('input[type="range"]') && r.width < 80)
              out.push(`${name} is ${r.width}px wide`);
          }
          return out;
        });
        expect(overflow, `${chapter} in ${lang}`).toEqual([]);
      }
    });
  }
});
