/**
 * `npm run bench -- --only first-frame`: time from navigation start to the first frame, of the
 * bare link (the welcome page) and of a 3D chapter (its first WebGL frame).
 * DESIGN.md, Budgets: first frame drawn within 1 s of the page loading, served locally, in
 * headless Chromium. Median of 5 loads, each in a fresh browser context (empty cache, no
 * storage, no service worker), so every load is a first visit.
 *
 * The first frame is the moment <html data-ready="true"> is set (see ./ready-stamp.ts).
 * Navigation Timing figures are printed beside it to show where the time goes (network,
 * parsing, scripts, first paint).
 * Exits 1 when the budget is missed, 2 when it could not measure.
 */
import { loadavg } from 'node:os';
import {
  appUrl,
  buildApp,
  launchChromium,
  newContext,
  openReady,
  runStep,
  serve,
  VIEWPORT,
} from './browser';
import { median, printTable, writeResults } from './harness';
import { readReady, stampReady } from './ready-stamp';

const BUDGET_MS = 1000;
const RUNS = 5;

interface Load {
  /** Navigation start → data-ready="true", ms. */
  readonly readyMs: number;
  readonly responseEndMs: number;
  readonly domContentLoadedMs: number;
  readonly loadEventEndMs: number;
  readonly firstContentfulPaintMs: number | null;
}

/** Reads the Navigation Timing entry once the page is ready. */
function readTimings() {
  const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
  const fcp = performance.getEntriesByName('first-contentful-paint')[0];
  return {
    responseEndMs: nav.responseEnd,
    domContentLoadedMs: nav.domContentLoadedEventEnd,
    loadEventEndMs: nav.loadEventEnd,
    firstContentfulPaintMs: fcp ? fcp.startTime : null,
  };
}

/**
 * The pages measured: the bare link (the welcome page, what a first visit sees) and the heaviest
 * 3D chapter opened directly, as a lecturer's link or embed does (its first WebGL frame).
 */
const PAGES = [
  { name: 'welcome (bare link)', params: null },
  { name: 'left (3D, ch=left)', params: { ch: 'left' } },
] as const;

async function main(): Promise<boolean> {
  const site = await serve(buildApp());
  const browser = await launchChromium();
  const loads: Load[][] = PAGES.map(() => []);
  try {
    for (let run = 0; run < RUNS; run++) {
      // Alternating, so that a change in the host's load falls on both pages alike.
      const order = run % 2 === 0 ? [0, 1] : [1, 0];
      for (const which of order) {
        const target = PAGES[which];
        const context = await newContext(browser);
        await context.addInitScript(stampReady);
        const page = await context.newPage();
        await openReady(page, target?.params ? appUrl(site, target.params) : site.url);
        // `load` may come after the first frame; wait for it so that loadEventEnd is filled in.
        await page.waitForFunction(() => performance.getEntriesByType('navigation')[0]?.duration);
        const { readyMs } = await readReady(page);
        loads[which]?.push({ readyMs, ...(await page.evaluate(readTimings)) });
        await context.close();
      }
    }
  } finally {
    await browser.close();
    await site.close();
  }

  const ms = (v: number | null) => (v === null ? '–' : v.toFixed(0));
  const results = PAGES.map((target, i) => {
    const runs = loads[i] ?? [];
    const readies = runs.map((l) => l.readyMs);
    const medianMs = median(readies);
    return { page: target.name, runs, readies, medianMs, pass: medianMs <= BUDGET_MS };
  });
  for (const result of results) {
    console.log(
      `${result.page}: ${site.url} at ${VIEWPORT.width}×${VIEWPORT.height}, ${RUNS} fresh contexts (ms)`,
    );
    printTable(
      ['run', 'response end', 'DOMContentLoaded', 'first paint', 'load end', 'first frame'],
      result.runs.map((l, i) => [
        `#${i + 1}`,
        ms(l.responseEndMs),
        ms(l.domContentLoadedMs),
        ms(l.firstContentfulPaintMs),
        ms(l.loadEventEndMs),
        ms(l.readyMs),
      ]),
    );
    console.log('');
  }
  printTable(
    ['page', 'median ms', 'min ms', 'max ms', 'budget', 'result'],
    results.map((r) => [
      r.page,
      ms(r.medianMs),
      ms(Math.min(...r.readies)),
      ms(Math.max(...r.readies)),
      `≤ ${BUDGET_MS} ms (median)`,
      r.pass ? 'PASS' : 'FAIL',
    ]),
  );
  const met = results.every((r) => r.pass);
  const file = writeResults('first-frame', {
    bench: 'first-frame',
    date: new Date().toISOString(),
    viewport: VIEWPORT,
    loadAverage: loadavg(),
    pages: results.map(({ page, runs, medianMs, pass }) => ({ page, runs, medianMs, pass })),
    budgetMs: BUDGET_MS,
    pass: met,
  });
  console.log(
    `\nWrote ${file} (load average ${loadavg()
      .map((l) => l.toFixed(2))
      .join(' ')})`,
  );
  return met;
}

runStep('first-frame', main);
