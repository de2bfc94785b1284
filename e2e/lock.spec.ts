import type { Locator, Page } from '@playwright/test';
import { registry } from '../src/chapters/registry';
import { expectDebugHook } from './debug-hook';
import { expect, gotoApp, test } from './fixtures';

// A locked embed (the Embed dialog's "Lock the parameters": `embed=1&lock=1`) keeps every
// parameter whatever the reader does; only the camera (and playback) may change.
const STATE = 'v=1&lang=en&phi=40&n=-1,1,1&theta=60&m=1,2,3&embed=1&lock=1';
/** The knobs at the axis tips, by their scene names (the chapters with a 3D scene have them). */
const KNOBS = ['axis n of q', 'axis m of p'];
/** Shortcut keys that change a parameter when the figure is not locked. */
const KEYS = [' ', 'ArrowRight', 'ArrowLeft', 'PageUp', 'PageDown', 'r', 'c', ']'];

/** The link's parameters, without the camera's and playback's, which lock leaves free. */
function lockedPart(url: string): Record<string, string> {
  const params = new URL(url).searchParams;
  const playing = params.has('play');
  params.delete('cam');
  params.delete('play');
  // While an angle plays it moves, and pausing writes where it got to.
  if (playing) for (const name of ['phi', 'theta']) params.delete(name);
  return Object.fromEntries(params);
}

/** The address bar's link, written at once (as when the page is left). */
async function linkNow(page: Page): Promise<string> {
  await page.evaluate(() => window.dispatchEvent(new PageTransitionEvent('pagehide')));
  return page.url();
}

/** Tries the control as a person would: a click, the keys of a slider, a typed value. */
async function activate(control: Locator): Promise<void> {
  const kind = await control.evaluate((el) => {
    const role = el.getAttribute('role');
    if (role === 'slider' || (el as HTMLInputElement).type === 'range') return 'slider';
    if (el.tagName === 'SELECT') return 'select';
    if (el.tagName === 'INPUT' && ['text', 'number', ''].includes((el as HTMLInputElement).type))
      return 'text';
    return 'click';
  });
  if (kind === 'slider') {
    await control.focus();
    for (const key of ['ArrowRight', 'PageUp', 'Home']) await control.press(key);
  } else if (kind === 'text') {
    await control.fill('12');
    await control.press('Enter');
  } else if (kind === 'select') {
    await control.selectOption({ index: 1 });
  } else {
    await control.click();
  }
}

for (const chapter of registry.ids) {
  test(`a locked embed of ${chapter} keeps its link whatever is clicked, typed or dragged`, async ({
    page,
  }) => {
    await gotoApp(page, `?${STATE}&ch=${chapter}`);
    await expectDebugHook(page);
    const before = lockedPart(await linkNow(page));
    expect(before.lock).toBe('1');
    // A knob that cannot turn its axis offers no keys for it.
    await expect(page.getByRole('button', { name: /turn it with the arrow keys/ })).toHaveCount(0);

    const controls = page
      .getByRole('main')
      .locator('button, input, select, textarea, summary, [role="slider"], [role="button"]');
    const count = await controls.count();
    let tried = 0;
    for (let i = 0; i < count; i++) {
      const control = controls.nth(i);
      if (!(await control.isVisible()) || !(await control.isEnabled())) continue;
      await activate(control);
      tried++;
    }
    for (const key of KEYS) {
      await page.locator('body').focus();
      await page.keyboard.press(key);
    }
    // Every knob dragged a good way across the figure, and the figure itself orbited.
    for (const knob of KNOBS) {
      const at = await page.evaluate((name) => window.__qgDebug?.screenPoint(name) ?? null, knob);
      if (!at) continue;
      await page.mouse.move(at.x, at.y);
      await page.mouse.down();
      await page.mouse.move(at.x + 60, at.y + 40, { steps: 8 });
      await page.mouse.up();
      tried++;
    }
    const canvas = await page.locator('canvas').boundingBox();
    if (canvas && canvas.width > 0) {
      await page.mouse.move(canvas.x + canvas.width * 0.2, canvas.y + canvas.height * 0.8);
      await page.mouse.down();
      await page.mouse.move(canvas.x + canvas.width * 0.4, canvas.y + canvas.height * 0.7, {
        steps: 8,
      });
      await page.mouse.up();
    }

    expect(lockedPart(await linkNow(page))).toEqual(before);
    // There were controls to try, and the parameters' own controls still look disabled.
    expect(count).toBeGreaterThan(0);
    test.info().annotations.push({ type: 'activated', description: `${tried} of ${count}` });
    const enabledInPanel = await page
      .getByRole('group', { name: 'Controls' })
      .locator('input, button, select, textarea')
      .evaluateAll((els) => els.filter((el) => !el.matches(':disabled')).length);
    expect(enabledInPanel).toBe(0);
  });
}
