/**
 * `npm run bench -- --only latency`: from a slider `input` event to the frame that shows it.
 * Issue 6: at most one frame, i.e. the change is drawn in the first rendering update after the
 * event. The angle is not playing, so the canvas draws on demand and only because of the change.
 *
 * Method (in the page, with the probe of frame-probe.ts numbering updates and hashing the pixels
 * of each frame three draws):
 * 1. Wait until the canvas is idle (no frame drawn for a few updates); remember the last pixels.
 * 2. After a random 0–17 ms (so the event falls at any phase of the 60 Hz tick), set the φ slider's
 *    value through the native setter and dispatch a bubbling `input` event, as a browser does;
 *    React's onChange sees it. Note the update count and performance.now() then.
 * 3. Wait for the first drawn frame whose pixels differ from those before the event. Its latency
 *    in frames is its update number minus the count at the event: 1 means drawn in the very next
 *    update. Frames drawn in between with unchanged pixels are counted as stale.
 * A busy rAF chain runs throughout so that every vsync tick is a rendering update, as during a
 * real drag. Repeated 50 times per chapter with 1° steps, walking back and forth.
 * Exits 1 when the budget is missed, 2 when it could not measure.
 */
import { loadavg } from 'node:os';
import type { ElementHandle } from '@playwright/test';
import {
  appUrl,
  buildApp,
  chapterIds,
  launchChromium,
  newContext,
  openReady,
  runStep,
  serve,
} from './browser';
import { type FrameProbe, installFrameProbe } from './frame-probe';
import { median, printTable, writeResults } from './harness';

const BUDGET_FRAMES = 1;
const REPS = 50;
const SLIDER_NAME = 'Quaternion angle φ of q';

interface Sample {
  /** Rendering updates from the event to the first frame showing the change. */
  readonly frames: number;
  /** ms from the event until that frame's GL commands were issued. */
  readonly ms: number;
  /** Frames drawn in between that still showed the old picture. */
  readonly stale: number;
  /** False if the pixels could not be read back, so the frame was taken on trust. */
  readonly verified: boolean;
}

/** In the page: the whole measurement for one slider (see the method above). */
async function measure({ slider, reps }: { slider: HTMLInputElement; reps: number }) {
  const MAX_WAIT = 120;
  const probe = (window as unknown as { __benchFrames: FrameProbe }).__benchFrames;
  const nextUpdate = () => new Promise<number>((done) => requestAnimationFrame(done));
  const sleep = (ms: number) => new Promise((done) => setTimeout(done, ms));
  let busy = true;
  const chain = () => {
    if (busy) requestAnimationFrame(chain);
  };
  requestAnimationFrame(chain);
  const setValue = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, 'value')?.set;
  if (!setValue) throw new Error('no native value setter');
  const lastPixels = () => probe.frames[probe.frames.length - 1]?.pixels ?? null;

  const samples: Sample[] = [];
  // Whole degrees: the slider's step is 1°, so a fractional start would snap unpredictably.
  let value = Math.round(Number(slider.value));
  let step = 1;
  try {
    for (let rep = -1; rep < reps; rep++) {
      // Idle: three updates in a row with no frame drawn.
      for (let quiet = 0; quiet < 3; ) {
        const drawn = probe.frames.length;
        await nextUpdate();
        quiet = probe.frames.length === drawn ? quiet + 1 : 0;
      }
      const before = lastPixels();
      const drawnBefore = probe.frames.length;
      await sleep(Math.random() * 17);
      if (value + step > Number(slider.max) || value + step < Number(slider.min)) step = -step;
      value += step;
      setValue.call(slider, String(value));
      const at = performance.now();
      const update = probe.updates;
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      let stale = 0;
      for (let waited = 1; ; waited++) {
        await nextUpdate();
        if (waited > MAX_WAIT) {
          // Never drawn is a missed budget, not a failure to measure: recorded as ∞ frames.
          const never = { frames: Number.POSITIVE_INFINITY, ms: Number.NaN, stale, verified: true };
          if (rep >= 0) samples.push(never);
          break;
        }
        const fresh = probe.frames.slice(drawnBefore);
        const shown = fresh.find((f) => f.pixels === null || f.pixels !== before);
        stale = fresh.filter((f) => f.pixels !== null && f.pixels === before).length;
        if (shown) {
          // rep −1 is a warm-up: it makes sure `before` is a real frame for rep 0.
          if (rep >= 0) {
            const verified = shown.pixels !== null;
            samples.push({ frames: shown.update - update, ms: shown.at - at, stale, verified });
          }
          break;
        }
      }
    }
  } finally {
    busy = false;
  }
  return samples;
}

async function main(): Promise<boolean> {
  const chapters = await chapterIds();
  const site = await serve(buildApp());
  const browser = await launchChromium();
  const results: Array<{ chapter: string; samples: Sample[] | null }> = [];
  try {
    for (const chapter of chapters) {
      const context = await newContext(browser);
      await context.addInitScript(installFrameProbe);
      const page = await context.newPage();
      await openReady(page, appUrl(site, { ch: chapter }));
      // A 2D chapter (complex numbers, matrices, the worked example) draws no WebGL frame.
      const has3d = await page.evaluate(
        () => '__qgDebug' in window && document.querySelector('canvas')?.checkVisibility() === true,
      );
      if (!has3d) {
        console.log(`  ${chapter}: no 3D scene; skipped`);
        results.push({ chapter, samples: null });
        await context.close();
        continue;
      }
      const slider = page.getByRole('slider', { name: SLIDER_NAME, exact: true });
      if ((await slider.count()) !== 1) {
        console.log(`  ${chapter}: no single "${SLIDER_NAME}" slider; skipped`);
        results.push({ chapter, samples: null });
      } else {
        const handle = (await slider.elementHandle()) as ElementHandle<HTMLInputElement>;
        const samples = await page.evaluate(measure, { slider: handle, reps: REPS });
        results.push({ chapter, samples });
      }
      await context.close();
    }
  } finally {
    await browser.close();
    await site.close();
  }

  const measured = results.filter((r) => r.samples !== null) as Array<{
    chapter: string;
    samples: Sample[];
  }>;
  if (measured.length === 0) throw new Error(`no chapter has a "${SLIDER_NAME}" slider`);
  const worst = Math.max(...measured.flatMap((r) => r.samples.map((s) => s.frames)));
  const met = worst <= BUDGET_FRAMES;
  console.log(`φ slider input → first frame showing it, ${REPS} changes per chapter, not playing`);
  printTable(
    [
      'chapter',
      'median frames',
      'max frames',
      'median ms',
      'max ms',
      'stale',
      'unverified',
      'result',
    ],
    measured.map(({ chapter, samples }) => {
      const frames = samples.map((s) => s.frames);
      const ms = samples.map((s) => s.ms);
      return [
        chapter,
        String(median(frames)),
        String(Math.max(...frames)),
        median(ms).toFixed(1),
        Math.max(...ms).toFixed(1),
        String(samples.reduce((n, s) => n + s.stale, 0)),
        String(samples.filter((s) => !s.verified).length),
        Math.max(...frames) <= BUDGET_FRAMES ? 'PASS' : 'FAIL',
      ];
    }),
  );
  console.log('');
  printTable(
    ['figure', 'frames', 'budget', 'result'],
    [['worst input latency', String(worst), `≤ ${BUDGET_FRAMES} frame`, met ? 'PASS' : 'FAIL']],
  );
  const file = writeResults('latency', {
    bench: 'latency',
    date: new Date().toISOString(),
    loadAverage: loadavg(),
    reps: REPS,
    chapters: results,
    worstFrames: worst,
    budgetFrames: BUDGET_FRAMES,
    pass: met,
  });
  console.log(
    `\nWrote ${file} (load average ${loadavg()
      .map((l) => l.toFixed(2))
      .join(' ')})`,
  );
  return met;
}

runStep('latency', main);
