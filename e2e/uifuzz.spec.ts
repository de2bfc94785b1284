/**
 * A seeded fuzz of what a restless user does (issue 16): slider keys, typed garbage, left- and
 * right-drags on the figure, window sizes from 320×480 to 2560×1440, language switches, play
 * storms, presets, toggles and chapter switches. At every checkpoint, with playback paused, the
 * page is healthy (no NaN, no non-finite scene value, no page error: the fixture fails on one)
 * and its link reopens to the same readouts, sliders, chapter and language.
 *
 * `QG_FUZZ_SEED` and `QG_FUZZ_ACTIONS` (600 here) replay or lengthen a run; `npm run fuzz` runs 3000 with a
 * fresh seed. The seed is printed, and named in the report, so a failure can be replayed.
 */
import type { Page } from '@playwright/test';
import { registry } from '../src/chapters/registry';
import { expectDebugHook } from './debug-hook';
import { expect, gotoApp, settle, test } from './fixtures';

const CHAPTER_IDS = registry.ids;
const SEED = Number(process.env.QG_FUZZ_SEED ?? 20261216) >>> 0;
const ACTIONS = Number(process.env.QG_FUZZ_ACTIONS ?? 600);
/** Actions between two checkpoints. */
const CHECK_EVERY = 150;

/** A small seeded generator (a linear congruential one), so that a run can be replayed. */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

const SLIDER_KEYS = [
  'ArrowLeft',
  'ArrowRight',
  'ArrowUp',
  'ArrowDown',
  'PageUp',
  'PageDown',
  'Home',
  'End',
];
const PAGE_KEYS = [' ', 'c', 'v', ']', '[', 'ArrowLeft', 'ArrowRight', 'r'];
const GARBAGE = [
  'abc',
  '',
  '   ',
  '1e999',
  '-1e999',
  'NaN',
  'Infinity',
  '-0',
  '0 0 0',
  '1 2',
  '1,5',
  '0,5 0,5 0,5',
  '1e-320 0 0',
  '٣',
  '🙂',
  '<b>x</b>',
  '90',
  '-180',
  '180',
  '3600000000000',
  '1 1 1',
  '0.0001 0 0',
];

/** What a reader sees: every readout's quaternion, every slider's value, chapter and language. */
async function snapshot(page: Page) {
  return page.evaluate(() => ({
    lang: document.documentElement.lang,
    title: document.querySelector('main h2')?.textContent ?? '',
    quats: [...document.querySelectorAll('main [data-quat]')].map((el) =>
      (el.getAttribute('data-quat') ?? '').split(',').map(Number),
    ),
    // An axis at a pole has no azimuth: its slider shows what float noise in n gives, and the
    // link, which writes n to 1e−6, reopens it at 0. Any azimuth there is the same axis.
    sliders: [...document.querySelectorAll<HTMLInputElement>('main input[type="range"]')].map(
      (el) => {
        const pair = el
          .closest('.axis-control')
          ?.querySelectorAll<HTMLInputElement>('input[type="range"]');
        const atPole = pair?.[0] === el && Math.abs(Number(pair[1]?.value)) === 90;
        return atPole ? 'any azimuth' : el.value;
      },
    ),
  }));
}

/**
 * How `reopened` differs from `shown`, as a reader could tell: the link keeps angles to 1e−4°
 * and axes to 1e−6, so a readout's component may move by a few millionths, never more.
 */
function differences(
  shown: Awaited<ReturnType<typeof snapshot>>,
  reopened: Awaited<ReturnType<typeof snapshot>>,
): string[] {
  const out: string[] = [];
  for (const key of ['lang', 'title'] as const)
    if (shown[key] !== reopened[key]) out.push(`${key}: ${shown[key]} → ${reopened[key]}`);
  if (shown.sliders.join() !== reopened.sliders.join())
    out.push(`sliders: ${shown.sliders.join()} → ${reopened.sliders.join()}`);
  if (shown.quats.length !== reopened.quats.length) out.push('a different number of readouts');
  shown.quats.forEach((q, i) => {
    const r = reopened.quats[i] ?? [];
    if (q.length !== 4 || q.some((x, k) => !(Math.abs(x - (r[k] ?? Number.NaN)) < 1e-5)))
      out.push(`readout ${i}: ${q.join()} → ${r.join()}`);
  });
  return out;
}

test(`a seeded UI fuzz: ${ACTIONS} actions keep the page healthy and its link true`, async ({
  page,
  context,
}) => {
  test.setTimeout(Math.max(900_000, ACTIONS * 1_000));
  test.info().annotations.push({ type: 'seed', description: String(SEED) });
  console.log(`uifuzz: seed ${SEED}, ${ACTIONS} actions (QG_FUZZ_SEED=${SEED} replays it)`);
  const next = random(SEED);
  const pick = <T>(items: readonly T[]): T => items[Math.floor(next() * items.length)] as T;
  await gotoApp(page, '?v=1&ch=left&lang=en');

  const main = page.locator('main');
  const sliders = main.getByRole('slider');
  const boxes = main.getByRole('textbox');
  const toggles = main.getByRole('checkbox');
  const presets = main.getByRole('combobox');
  const playButtons = main.locator('.play-button');
  const canvas = page.locator('canvas');
  // A control that vanished between counting and acting (a chapter or size change hid it) is
  // the test's race, not the page's failure: such an action gives up quickly and the run goes on.
  const act = { timeout: 3_000 };
  let missed = 0;
  let doing = '';
  const missedBy: Record<string, number> = {};
  const miss = () => {
    missed++;
    missedBy[doing] = (missedBy[doing] ?? 0) + 1;
  };
  const counts: Record<string, number> = {};
  const did = (kind: string) => {
    doing = kind;
    counts[kind] = (counts[kind] ?? 0) + 1;
  };

  async function drag(button: 'left' | 'right') {
    const box = await canvas.boundingBox();
    if (!box || !(await canvas.isVisible())) return miss();
    const x = box.x + box.width * (0.2 + 0.6 * next());
    const y = box.y + box.height * (0.2 + 0.6 * next());
    await page.mouse.move(x, y);
    await page.mouse.down({ button });
    for (let step = 1; step <= 4; step++) {
      await page.mouse.move(x + (next() - 0.5) * 300, y + (next() - 0.5) * 300, { steps: 2 });
    }
    await page.mouse.up({ button });
  }

  async function checkpoint(at: number) {
    doing = 'pause at a checkpoint';
    // Playback paused: the link then holds every angle as shown.
    // The buttons are pressed in the page, in one go: a chapter that is still loading may swap
    // them between a count and a click, and a phone's closed sheet hides them from a real click.
    await expect(page.locator('main[aria-busy="true"], .scene-loading')).toHaveCount(0);
    const playing = playButtons.and(page.locator('[aria-pressed="true"]'));
    await expect(async () => {
      await playButtons.evaluateAll((buttons) => {
        for (const b of buttons)
          if (b.getAttribute('aria-pressed') === 'true') (b as HTMLButtonElement).click();
      });
      await expect(playing).toHaveCount(0, { timeout: 1_000 });
    }).toPass({ timeout: 15_000 });
    await settle(page);
    // A typed "NaN" is quoted back in the refusal (“NaN” is not a number); never shown as a value.
    await expect(page.locator('body')).not.toContainText(/(?<![“«])(NaN|Infinity)(?![”»])/);
    // On a phone with the sheet closed the title is in the hidden sheet, and the chapter is the
    // tab marked current.
    await expect(page.locator('#chapter-title')).toHaveText(/\S/);
    await expect(page.locator('header nav [aria-current="page"]')).toHaveCount(1);
    if (await canvas.isVisible()) {
      await expectDebugHook(page);
      expect(await page.evaluate(() => window.__qgDebug?.nonFinite()), `at ${at}`).toBe(0);
    }
    const shown = await snapshot(page);
    const link = page.url();
    const reopened = await context.newPage();
    // The same size, so the same layout: a phone's sheet bar has a slider of its own.
    const size = page.viewportSize();
    if (size) await reopened.setViewportSize(size);
    await reopened.goto(link);
    await expect(reopened.locator('main h2')).toHaveText(shown.title);
    await expect
      .poll(
        async () => differences(shown, await snapshot(reopened)),
        `the link at action ${at}: ${link}`,
      )
      .toEqual([]);
    await reopened.close();
    // Progress, so that a run cut short by its timeout says how far it came.
    console.log(`uifuzz: checkpoint at action ${at} passed (${missed} missed so far)`);
  }

  for (let i = 0; i < ACTIONS; i++) {
    const roll = next();
    if (roll < 0.3) {
      const n = await sliders.count();
      if (n === 0) continue;
      did('slider key');
      await sliders
        .nth(Math.floor(next() * n))
        .press(pick(SLIDER_KEYS), act)
        .catch(miss);
    } else if (roll < 0.42) {
      const n = await boxes.count();
      if (n === 0) continue;
      did('typed');
      const box = boxes.nth(Math.floor(next() * n));
      await box.fill(pick(GARBAGE), act).catch(miss);
      await box.press(next() < 0.5 ? 'Enter' : 'Tab', act).catch(miss);
    } else if (roll < 0.52) {
      // A chapter with only a 2D figure has no view to drag.
      if (!(await canvas.isVisible())) continue;
      did(roll < 0.47 ? 'left-drag' : 'right-drag');
      await drag(roll < 0.47 ? 'left' : 'right');
    } else if (roll < 0.57) {
      did('resize');
      await page.setViewportSize({
        width: 320 + Math.floor(next() * (2560 - 320)),
        height: 480 + Math.floor(next() * (1440 - 480)),
      });
    } else if (roll < 0.61) {
      did('language');
      const lang = await page.evaluate(() => document.documentElement.lang);
      await page
        .getByRole('button', { name: lang === 'en' ? 'Русский' : 'English', exact: true })
        .click(act)
        .catch(miss);
    } else if (roll < 0.68) {
      did('play storm');
      const shownPlay = main.locator('.play-button:visible');
      const n = await shownPlay.count();
      for (let k = 0, presses = 2 + Math.floor(next() * 8); k < presses; k++) {
        if (n > 0 && next() < 0.5)
          await shownPlay
            .nth(Math.floor(next() * n))
            .click(act)
            .catch(miss);
        else await page.locator('body').press(' ');
      }
    } else if (roll < 0.74) {
      const n = await toggles.count();
      if (n === 0) continue;
      did('toggle');
      await toggles
        .nth(Math.floor(next() * n))
        .click(act)
        .catch(miss);
    } else if (roll < 0.78) {
      const n = await presets.count();
      if (n === 0) continue;
      did('preset');
      const select = presets.first();
      const values = await select
        .locator('option')
        .evaluateAll((options) =>
          options.map((o) => (o as HTMLOptionElement).value).filter(Boolean),
        );
      if (values.length > 0) await select.selectOption(pick(values), act).catch(miss);
    } else if (roll < 0.9) {
      did('page key');
      await page.locator('body').press(pick(PAGE_KEYS));
    } else {
      did('chapter');
      // The chapter tabs in either language (chapterNav finds them by their English name).
      const tab = page
        .locator('header nav')
        .getByRole('button')
        .nth(Math.floor(next() * CHAPTER_IDS.length));
      await tab.click(act).catch(miss);
    }
    if (i % CHECK_EVERY === CHECK_EVERY - 1) await checkpoint(i + 1);
  }
  await checkpoint(ACTIONS);
  console.log(`uifuzz: ${JSON.stringify(counts)}, ${missed} missed: ${JSON.stringify(missedBy)}`);
  // Every kind of action ran, and nearly every action found its control.
  for (const kind of [
    'slider key',
    'typed',
    'left-drag',
    'right-drag',
    'resize',
    'language',
    'play storm',
    'chapter',
  ]) {
    expect(counts[kind] ?? 0, kind).toBeGreaterThan(0);
  }
  expect(missed).toBeLessThan(ACTIONS * 0.05);
});
