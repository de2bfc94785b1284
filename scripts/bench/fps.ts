/**
 * `npm run bench -- --only fps`: frame rate while φ plays, in every chapter, with software WebGL.
 * DESIGN.md, Budgets: in the heaviest chapter, headless Chromium with software WebGL at
 * 1280×800 holds ≥ 55 frames/s with vsync.
 *
 * The browser is a machine without a GPU: SwiftShader for WebGL, software compositing (see
 * NO_GPU_ARGS in ./browser.ts). Each 3D chapter is opened as `?v=1&ch=<id>&play=1` in a fresh
 * context, left to warm up for 3 s (shaders compiled, the dynamic resolution settled), then
 * requestAnimationFrame callbacks are counted in the page for 5 s; the pixel ratio the app drew
 * at is reported beside the rate. Chapters without a 3D scene (complex numbers, matrices, the
 * worked example) draw no WebGL frame, and chapters that play no angle (the converter, the Euler
 * chapter) draw one only on a change: both are listed as not measured. rAF alone could mislead (the loop may tick without drawing), so three's own frame
 * counter, renderer.info.render.frame via window.__qgDebug, is read before and after too: a
 * frame counts only if it was both a rAF tick and a render, so the budget uses the lower rate.
 * Everything is measured twice, with vsync (Chromium's default 60 Hz pacing) and uncapped
 * (a second browser launched with --disable-gpu-vsync --disable-frame-rate-limit), and beside
 * an empty R3F canvas built from scripts/bench/empty-canvas/, in the same run, as the baseline.
 * Exits 1 when the budget is missed, 2 when it could not measure.
 */
import { loadavg } from 'node:os';
import {
  appUrl,
  buildApp,
  buildEmptyCanvas,
  CannotMeasure,
  chapterIds,
  launchChromium,
  newContext,
  openReady,
  runStep,
  type Served,
  serve,
  stillChapterIds,
  VIEWPORT,
} from './browser';
import { printTable, writeResults } from './harness';

const BUDGET_FPS = 55;
/**
 * Long enough for shaders to compile and for the app's dynamic resolution (SceneCanvas.tsx,
 * AdaptiveResolution: one step a second at most) to settle where the frame rate holds.
 */
const WARMUP_MS = 3000;
const WINDOW_MS = 5000;
const EMPTY = 'empty R3F canvas';

interface Rate {
  /** requestAnimationFrame callbacks per second. */
  readonly rafPerS: number;
  /** Frames three rendered per second (renderer.info.render.frame). */
  readonly renderedPerS: number;
  /** The longest gap between two rAF callbacks, ms: a stutter shows here, not in the mean. */
  readonly longestFrameMs: number;
  /** The canvas's pixel ratio at the end (the app lowers it while playing on a slow machine). */
  readonly pixelRatio: number | null;
}

/** In the page: waits, then counts rAF callbacks and three's rendered frames over a window. */
async function countFrames(times: { warmupMs: number; windowMs: number }): Promise<Rate> {
  type Debug = { render: () => { frame: number }; pixelRatio?: () => number };
  const debug = (window as unknown as { __qgDebug?: Debug }).__qgDebug;
  if (!debug) throw new Error('window.__qgDebug is missing');
  await new Promise((done) => setTimeout(done, times.warmupMs));
  // Start on a frame boundary so that the window holds whole frames.
  let last = await new Promise<number>((done) =>
    requestAnimationFrame(() => done(performance.now())),
  );
  const start = last;
  const frame0 = debug.render().frame;
  let ticks = 0;
  let longest = 0;
  await new Promise<void>((done) => {
    const tick = () => {
      const now = performance.now();
      ticks++;
      longest = Math.max(longest, now - last);
      last = now;
      if (now - start < times.windowMs) requestAnimationFrame(tick);
      else done();
    };
    requestAnimationFrame(tick);
  });
  const seconds = (last - start) / 1000;
  return {
    rafPerS: ticks / seconds,
    renderedPerS: (debug.render().frame - frame0) / seconds,
    longestFrameMs: longest,
    pixelRatio: debug.pixelRatio?.() ?? null,
  };
}

/** One pass over every page with one browser: vsync or uncapped. */
async function measureAll(
  uncapped: boolean,
  pages: ReadonlyArray<{ name: string; url: string }>,
): Promise<Map<string, Rate>> {
  const browser = await launchChromium(uncapped);
  const rates = new Map<string, Rate>();
  try {
    for (const { name, url } of pages) {
      const context = await newContext(browser);
      const page = await context.newPage();
      await openReady(page, url);
      // A 2D chapter (complex numbers, the algebra table…) draws no WebGL frame: nothing to count.
      const has3d = await page.evaluate(
        () => '__qgDebug' in window && document.querySelector('canvas')?.checkVisibility() === true,
      );
      if (!has3d) {
        console.log(`  ${uncapped ? 'uncapped' : 'vsync   '} ${name}: no 3D scene, not measured`);
        await context.close();
        continue;
      }
      const rate = await page.evaluate(countFrames, { warmupMs: WARMUP_MS, windowMs: WINDOW_MS });
      if (rate.renderedPerS <= 0)
        throw new CannotMeasure(`${name}: nothing rendered while playing`);
      rates.set(name, rate);
      console.log(
        `  ${uncapped ? 'uncapped' : 'vsync   '} ${name}: ${rate.rafPerS.toFixed(1)} rAF/s, ` +
          `${rate.renderedPerS.toFixed(1)} rendered/s, longest frame ${rate.longestFrameMs.toFixed(0)} ms, ` +
          `pixel ratio ${rate.pixelRatio?.toFixed(3) ?? '–'}`,
      );
      await context.close();
    }
  } finally {
    await browser.close();
  }
  return rates;
}

/** Frames that were both a rAF tick and a render: the rate a person sees. */
const drawn = (r: Rate | undefined) => (r ? Math.min(r.rafPerS, r.renderedPerS) : Number.NaN);

async function main(): Promise<boolean> {
  const still = await stillChapterIds();
  for (const id of still) console.log(`  ${id}: plays no angle, not measured`);
  const chapters = (await chapterIds()).filter((id) => !still.has(id));
  const appDir = buildApp();
  const emptyDir = await buildEmptyCanvas();
  const sites: Served[] = [await serve(appDir), await serve(emptyDir)];
  const [app, empty] = sites as [Served, Served];
  const pages = [
    ...chapters.map((id) => ({ name: id, url: appUrl(app, { ch: id, play: '1' }) })),
    { name: EMPTY, url: empty.url },
  ];
  const loadBefore = loadavg();
  let vsync: Map<string, Rate>;
  let uncapped: Map<string, Rate>;
  try {
    vsync = await measureAll(false, pages);
    uncapped = await measureAll(true, pages);
  } finally {
    for (const site of sites) await site.close();
  }

  const f = (v: number) => v.toFixed(1);
  const measured = pages.filter(({ name }) => vsync.has(name));
  const rows = measured.map(({ name }) => {
    const v = vsync.get(name);
    const u = uncapped.get(name);
    return [
      name,
      f(drawn(v)),
      f(v?.rafPerS ?? Number.NaN),
      f(v?.renderedPerS ?? Number.NaN),
      (v?.longestFrameMs ?? Number.NaN).toFixed(0),
      v?.pixelRatio?.toFixed(2) ?? '–',
      f(drawn(u)),
      u?.pixelRatio?.toFixed(2) ?? '–',
    ];
  });
  const scenes = chapters.filter((id) => vsync.has(id));
  if (scenes.length === 0) throw new CannotMeasure('no chapter drew a 3D scene');
  const heaviest = scenes.reduce((a, b) => (drawn(vsync.get(b)) < drawn(vsync.get(a)) ? b : a));
  const heaviestFps = drawn(vsync.get(heaviest));
  const met = heaviestFps >= BUDGET_FPS;

  console.log(
    `\nφ playing, ${VIEWPORT.width}×${VIEWPORT.height}, software WebGL (SwiftShader) and software compositing, ` +
      `${WINDOW_MS / 1000} s after ${WARMUP_MS / 1000} s warm-up (frames/s)`,
  );
  printTable(
    [
      'page',
      'vsync fps',
      'rAF/s',
      'rendered/s',
      'longest ms',
      'pixel ratio',
      'uncapped fps',
      'pixel ratio',
    ],
    rows,
  );
  console.log('');
  printTable(
    ['figure', 'fps', 'budget', 'result'],
    [
      [
        `heaviest chapter (${heaviest}), vsync`,
        f(heaviestFps),
        `≥ ${BUDGET_FPS} fps`,
        met ? 'PASS' : 'FAIL',
      ],
    ],
  );
  const toObject = (rates: Map<string, Rate>) => Object.fromEntries(rates);
  const file = writeResults('fps', {
    bench: 'fps',
    date: new Date().toISOString(),
    viewport: VIEWPORT,
    warmupMs: WARMUP_MS,
    windowMs: WINDOW_MS,
    loadAverage: { before: loadBefore, after: loadavg() },
    vsync: toObject(vsync),
    uncapped: toObject(uncapped),
    heaviest: { chapter: heaviest, vsyncFps: heaviestFps },
    budgetFps: BUDGET_FPS,
    pass: met,
  });
  console.log(
    `\nWrote ${file} (load average ${loadavg()
      .map((l) => l.toFixed(2))
      .join(' ')})`,
  );
  return met;
}

runStep('fps', main);
