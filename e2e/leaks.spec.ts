import { registry } from '../src/chapters/registry';
import { expectDebugHook } from './debug-hook';
import { chapterNav, expect, gotoApp, settle, test } from './fixtures';

const CHAPTER_IDS = registry.ids;

test('10 000 slider changes and 50 chapter switches leak no geometry, texture, context or heap', async ({
  page,
}) => {
  test.setTimeout(600_000);
  // Count every WebGL context the page ever creates on a canvas in the document, and keep the
  // ones made on a canvas outside it: the page's question "is there WebGL 2?" makes one such
  // probe, which it must release at once.
  await page.addInitScript(() => {
    window.__qgContexts = 0;
    window.__qgProbes = [];
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (
      this: HTMLCanvasElement,
      kind: string,
      ...rest: unknown[]
    ) {
      const before = (this as unknown as { __qgHasContext?: boolean }).__qgHasContext;
      const context = (original as (...a: unknown[]) => unknown).call(this, kind, ...rest);
      if (context && !before && kind.startsWith('webgl')) {
        (this as unknown as { __qgHasContext?: boolean }).__qgHasContext = true;
        if (this.isConnected) window.__qgContexts = (window.__qgContexts ?? 0) + 1;
        else window.__qgProbes?.push(context as WebGL2RenderingContext);
      }
      return context;
    } as typeof original;
  });
  await gotoApp(page, '?v=1&ch=left&lang=en');
  const cdp = await page.context().newCDPSession(page);
  const heap = async () => {
    await cdp.send('HeapProfiler.collectGarbage');
    return (await cdp.send('Runtime.getHeapUsage')).usedSize;
  };
  // Warm up once through every chapter so that lazily made things exist before the baseline.
  const nav = chapterNav(page).getByRole('button');
  const left = chapterNav(page).getByRole('button', { name: 'Left multiplication' });
  for (let i = 0; i < CHAPTER_IDS.length; i++) {
    await nav.nth(i).click();
    await settle(page);
  }
  await left.click();
  await settle(page);
  await expectDebugHook(page);
  const startMemory = await page.evaluate(() => window.__qgDebug?.memory());
  const startContexts = await page.evaluate(() => window.__qgContexts);
  const startHeap = await heap();
  // Every chapter has drawn: there is something that could leak.
  expect(startMemory?.geometries).toBeGreaterThan(0);

  // 10 000 slider changes, as input events on the φ slider.
  await page.evaluate(async () => {
    const slider = document.querySelector<HTMLInputElement>('input[type="range"]');
    if (!slider) throw new Error('no slider');
    const setValue = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, 'value')?.set;
    for (let i = 0; i < 10_000; i++) {
      setValue?.call(slider, String((i % 360) - 180));
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      if (i % 500 === 0) await new Promise((r) => requestAnimationFrame(r));
    }
  });
  // 50 chapter switches, ending where we started.
  for (let i = 0; i < 50; i++) {
    await nav.nth(i % CHAPTER_IDS.length).click();
    await settle(page);
  }
  await left.click();
  await settle(page);

  const endMemory = await page.evaluate(() => window.__qgDebug?.memory());
  expect(endMemory).toEqual(startMemory);
  expect(await page.evaluate(() => window.__qgContexts)).toBe(startContexts);
  expect(startContexts).toBe(1);
  // The probe, once, and released: the page holds one live context, the canvas's.
  expect(
    await page.evaluate(() => window.__qgProbes?.map((probe) => probe.isContextLost())),
  ).toEqual([true]);
  expect(await page.locator('canvas').count()).toBe(1);
  const growth = (await heap()) - startHeap;
  expect(growth).toBeLessThan(5 * 1024 * 1024);
});
