/**
 * `npm run bench -- --only phone`: the first frame on a phone-like connection and CPU, against
 * an empty R3F canvas built from the same node_modules (scripts/bench/empty-canvas/).
 * DESIGN.md, Budgets: with 1.6 Mbit/s down, 150 ms round trip and the CPU slowed 4×, the first
 * frame takes at most 1.25× that of the empty canvas, measured side by side in one run.
 *
 * Each load is a first visit: a fresh browser context (empty HTTP cache, no service worker),
 * checked to be uncontrolled by a service worker when its first script runs. The throttling is
 * Chromium's own, set through CDP on the page before it navigates: Network.emulateNetworkConditions
 * (200 000 bytes/s down, 93 750 up, 150 ms latency) and Emulation.setCPUThrottlingRate 4. It
 * applies to the page's requests only, so the service worker's precache (which the app starts
 * after its first frame) is fetched at full speed rather than competing for the link as on a phone.
 * The two pages alternate, the first of each round swapping, RUNS loads each, at the benchmark
 * viewport; the figure is the time from navigation start to data-ready (./ready-stamp.ts), and
 * the ratio is that of the medians. Exits 1 when the budget is missed, 2 when it could not
 * measure.
 */
import { availableParallelism, loadavg } from 'node:os';
import type { Browser } from '@playwright/test';
import {
  appUrl,
  buildApp,
  buildEmptyCanvas,
  launchChromium,
  newContext,
  openReady,
  runStep,
  type Served,
  serve,
  VIEWPORT,
} from './browser';
import { median, printTable, writeResults } from './harness';
import { readReady, stampReady } from './ready-stamp';

/**
 * The app's page: the heaviest 3D chapter opened directly, as a lecturer's link does, so that
 * both pages end on a first WebGL frame (the bare link's welcome page draws none).
 */
const APP_PAGE = { ch: 'left' } as const;

const BUDGET_RATIO = 1.25;
const RUNS = 5;
/** A phone on a slow 4G link (Lighthouse's mobile settings). */
const PHONE = {
  downloadBytesPerS: 1.6e6 / 8,
  uploadBytesPerS: 750e3 / 8,
  latencyMs: 150,
  cpuSlowdown: 4,
} as const;
/** Throttled, a load takes seconds; an unthrottled one well under a second. */
const LOAD_TIMEOUT_MS = 120_000;

interface PhoneLoad {
  /** Navigation start → data-ready, ms. */
  readonly readyMs: number;
  /** Navigation start → the last script to arrive before data-ready, ms (the network's part). */
  readonly scriptsInMs: number;
}

/** In the page: when the last script fetched before the first frame had arrived. */
function lastScriptBefore(readyMs: number): number {
  const scripts = performance
    .getEntriesByType('resource')
    .filter(
      (e) => e.name.endsWith('.js') && (e as PerformanceResourceTiming).responseEnd <= readyMs,
    );
  return Math.max(0, ...scripts.map((e) => (e as PerformanceResourceTiming).responseEnd));
}

/** One first visit of `url` on the phone-like connection. */
async function phoneLoad(browser: Browser, url: string): Promise<PhoneLoad> {
  const context = await newContext(browser);
  try {
    await context.addInitScript(stampReady);
    const page = await context.newPage();
    const cdp = await context.newCDPSession(page);
    await cdp.send('Network.enable');
    await cdp.send('Network.emulateNetworkConditions', {
      offline: false,
      latency: PHONE.latencyMs,
      downloadThroughput: PHONE.downloadBytesPerS,
      uploadThroughput: PHONE.uploadBytesPerS,
    });
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: PHONE.cpuSlowdown });
    await openReady(page, url, LOAD_TIMEOUT_MS);
    const { readyMs } = await readReady(page);
    return { readyMs, scriptsInMs: await page.evaluate(lastScriptBefore, readyMs) };
  } finally {
    await context.close();
  }
}

async function main(): Promise<boolean> {
  const appDir = buildApp();
  const emptyDir = await buildEmptyCanvas();
  const sites: Served[] = [await serve(appDir), await serve(emptyDir)];
  const [app, empty] = sites as [Served, Served];
  const loadBefore = loadavg();
  const loads: Record<'app' | 'empty', PhoneLoad[]> = { app: [], empty: [] };
  const browser = await launchChromium();
  try {
    for (let run = 0; run < RUNS; run++) {
      const order = run % 2 === 0 ? (['app', 'empty'] as const) : (['empty', 'app'] as const);
      for (const which of order) {
        const load = await phoneLoad(browser, which === 'app' ? appUrl(app, APP_PAGE) : empty.url);
        loads[which].push(load);
        console.log(
          `  #${run + 1} ${which.padEnd(5)} first frame ${load.readyMs.toFixed(0)} ms, ` +
            `last script in at ${load.scriptsInMs.toFixed(0)} ms`,
        );
      }
    }
  } finally {
    await browser.close();
    for (const site of sites) await site.close();
  }

  const appMs = loads.app.map((l) => l.readyMs);
  const emptyMs = loads.empty.map((l) => l.readyMs);
  const appMedian = median(appMs);
  const emptyMedian = median(emptyMs);
  const ratio = appMedian / emptyMedian;
  const met = ratio <= BUDGET_RATIO;
  const ms = (v: number) => v.toFixed(0);
  console.log(
    `\nFirst frame, ${(PHONE.downloadBytesPerS * 8e-6).toFixed(1)} Mbit/s down, ${PHONE.latencyMs} ms latency, ` +
      `CPU ${PHONE.cpuSlowdown}× slower, ${VIEWPORT.width}×${VIEWPORT.height}, ${RUNS} fresh loads each (ms)`,
  );
  const row = (page: string, of: readonly PhoneLoad[]) => {
    const ready = of.map((l) => l.readyMs);
    const scriptsIn = median(of.map((l) => l.scriptsInMs));
    return [page, ms(median(ready)), ms(Math.min(...ready)), ms(Math.max(...ready)), ms(scriptsIn)];
  };
  printTable(
    ['page', 'median', 'min', 'max', 'last script in (median)'],
    [row('the app', loads.app), row('empty R3F canvas', loads.empty)],
  );
  console.log('');
  printTable(
    ['figure', 'ratio', 'budget', 'result'],
    [['app ÷ empty canvas', ratio.toFixed(2), `≤ ${BUDGET_RATIO}×`, met ? 'PASS' : 'FAIL']],
  );
  const file = writeResults('phone', {
    bench: 'phone',
    date: new Date().toISOString(),
    conditions: PHONE,
    viewport: VIEWPORT,
    loadAverage: { before: loadBefore, after: loadavg() },
    loads,
    appMedianMs: appMedian,
    emptyMedianMs: emptyMedian,
    ratio,
    budgetRatio: BUDGET_RATIO,
    pass: met,
  });
  const load = loadavg();
  console.log(`\nWrote ${file} (load average ${load.map((l) => l.toFixed(2)).join(' ')})`);
  if ((load[0] ?? 0) > availableParallelism()) {
    console.log(
      `NOTE: more runnable work than the ${availableParallelism()} cores; the throttled CPU ` +
        'of each load is slowed further by it, so these figures are rough.',
    );
  }
  return met;
}

runStep('phone', main);
