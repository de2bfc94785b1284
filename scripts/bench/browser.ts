/**
 * What the browser benchmarks share: the instrumented build of the app and the empty canvas,
 * a local server for them, Debian's Chromium with software WebGL, and the list of chapters.
 */
import { spawnSync } from 'node:child_process';
import { readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { type Browser, type BrowserContext, chromium, type Page } from '@playwright/test';
import react from '@vitejs/plugin-react';
import { build } from 'vite';
import { CHROMIUM_ARGS, findChromium } from '../../e2e/browser.mjs';
import { ROOT } from './harness';
import { type Served, serveCompressed } from './static-host';

/** DESIGN.md, Budgets: frame rate is judged at 1280×800, one device pixel per CSS pixel. */
export const VIEWPORT = { width: 1280, height: 800 } as const;

/**
 * The machine the budgets describe has no GPU at all. On such a machine Chrome draws WebGL with
 * SwiftShader and composites the page in software (chrome://gpu: "Compositing: Software only").
 * The e2e flags alone make Chromium composite with SwiftShader's GL as well, a combination no
 * real browser runs, in which the display's vsync swap and the WebGL frame queue behind each
 * other on one thread: an empty canvas then made 57 frames/s and a single lit box 34.
 */
export const NO_GPU_ARGS = ['--disable-gpu-compositing'] as const;

/** Without these, Chromium paces frames to its (virtual) 60 Hz display even when headless. */
export const UNCAPPED_ARGS = ['--disable-gpu-vsync', '--disable-frame-rate-limit'] as const;

/**
 * The build the browser steps serve: instrumented, so that window.__qgDebug (three's counters,
 * the shader programs) exists; the app exposes it only in builds made with VITE_QG_DEBUG=1.
 * It is the directory `npm run build:test` writes for the e2e tests, so one build serves both.
 */
export const APP_DIST = resolve(ROOT, 'dist-test');

/** A sub-path, as the site is deployed, so that the relative base is exercised too. */
const BASE_PATH = '/quaternion-geometry/';

/** A step that could not measure (as opposed to one that measured a missed budget): exit 2. */
export class CannotMeasure extends Error {}

/** Newest modification time under `path` (a file or a directory tree), in ms. */
function newestMtime(path: string): number {
  const info = statSync(path, { throwIfNoEntry: false });
  if (!info) return 0;
  if (!info.isDirectory()) return info.mtimeMs;
  let newest = info.mtimeMs;
  for (const name of readdirSync(path)) newest = Math.max(newest, newestMtime(join(path, name)));
  return newest;
}

/**
 * Builds the instrumented app into APP_DIST (`VITE_QG_DEBUG=1 vite build --outDir dist-test`)
 * with the project's own vite.config.ts, when it is missing or older than its sources, so that
 * no step measures stale code. Type checking is left to `npm run build`: a benchmark measures
 * what the bundler makes.
 */
export function buildApp(): string {
  const sources = [
    'src',
    'index.html',
    'vite.config.ts',
    'build',
    'package.json',
    'package-lock.json',
  ];
  const built = statSync(join(APP_DIST, 'index.html'), { throwIfNoEntry: false })?.mtimeMs ?? 0;
  if (!sources.some((s) => newestMtime(resolve(ROOT, s)) > built)) return APP_DIST;
  const vite = resolve(ROOT, 'node_modules/vite/bin/vite.js');
  const args = [vite, 'build', '--outDir', APP_DIST, '--emptyOutDir', '--logLevel', 'warn'];
  console.log(`building the app: VITE_QG_DEBUG=1 vite build --outDir ${APP_DIST}`);
  const env = { ...process.env, VITE_QG_DEBUG: '1' };
  const result = spawnSync(process.execPath, args, { cwd: ROOT, stdio: 'inherit', env });
  if (result.status !== 0) throw new CannotMeasure(`vite build failed (exit ${result.status})`);
  return APP_DIST;
}

/**
 * Builds scripts/bench/empty-canvas/ (an R3F canvas with nothing in it) with Vite's JS API,
 * from the same node_modules but without the app's vite.config.ts: the baseline that the fps
 * and phone steps measure the app against.
 */
export async function buildEmptyCanvas(): Promise<string> {
  const outDir = resolve(ROOT, 'bench-results', 'empty-dist');
  await build({
    root: resolve(ROOT, 'scripts/bench/empty-canvas'),
    base: './',
    configFile: false,
    plugins: [react()],
    // three and R3F make one chunk of about 1 MB; that is the point of the page.
    build: { outDir, emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 2000 },
    logLevel: 'warn',
  });
  return outDir;
}

export type { Served };

/**
 * Serves a built directory on a free local port, under BASE_PATH, gzipped as a static host
 * serves it (./static-host.ts).
 */
export async function serve(dir: string): Promise<Served> {
  return serveCompressed(dir, BASE_PATH);
}

/** URL of the app with the given query, e.g. appUrl(site, { ch: 'left', play: '1' }). */
export function appUrl(site: Served, params: Readonly<Record<string, string>> = {}): string {
  const query = new URLSearchParams({ v: '1', ...params });
  return `${site.url}?${query}`;
}

/** Headless Chromium with software WebGL (SwiftShader); `uncapped` lifts the 60 Hz pacing. */
export async function launchChromium(uncapped = false): Promise<Browser> {
  const { path } = findChromium();
  const args = [...CHROMIUM_ARGS, ...NO_GPU_ARGS, ...(uncapped ? UNCAPPED_ARGS : [])];
  return chromium.launch({ executablePath: path, args, headless: true });
}

/**
 * tsx compiles these files with esbuild's keepNames, which wraps named functions in a
 * `__name(fn, 'name')` helper. Functions handed to page.evaluate are sent as source text, so the
 * page needs the helper too; an identity is enough.
 */
const NAME_HELPER = 'globalThis.__name ??= (fn) => fn;';

/** A fresh context (no cache, no storage) at the benchmark viewport. */
export async function newContext(browser: Browser): Promise<BrowserContext> {
  const context = await browser.newContext({
    viewport: VIEWPORT,
    deviceScaleFactor: 1,
    locale: 'en-US',
  });
  await context.addInitScript({ content: NAME_HELPER });
  return context;
}

/** In the page: resolves once <html data-ready="true"> is set (at once if it is). */
function whenReady(): Promise<void> {
  return new Promise((resolve) => {
    const root = document.documentElement;
    if (root.dataset.ready === 'true') return resolve();
    const observer = new MutationObserver(() => {
      if (root.dataset.ready !== 'true') return;
      observer.disconnect();
      resolve();
    });
    observer.observe(root, { attributes: true, attributeFilter: ['data-ready'] });
  });
}

/**
 * Opens `url` and waits for <html data-ready="true"> (the first WebGL frame is drawn).
 * A page error makes the figures meaningless, so it is raised rather than measured around.
 * The wait is one function evaluated in the page, which the page itself wakes: Playwright's
 * `waitForFunction` would first install its selector engine in the page and then poll every
 * frame, ~200 ms of the main thread at a 4× slower CPU, in the middle of the load it measures.
 */
export async function openReady(page: Page, url: string, timeoutMs = 30_000): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  const started = Date.now();
  await page.goto(url, { waitUntil: 'load', timeout: timeoutMs });
  let timer: NodeJS.Timeout | undefined;
  const timedOut = new Promise<'timeout'>((resolve) => {
    timer = setTimeout(() => resolve('timeout'), Math.max(0, timeoutMs - (Date.now() - started)));
  });
  const outcome = await Promise.race([page.evaluate(whenReady), timedOut]).finally(() =>
    clearTimeout(timer),
  );
  if (outcome === 'timeout') {
    throw new CannotMeasure(`${url} never became ready; page errors: ${errors.join('; ') || '–'}`);
  }
  if (errors.length > 0) throw new CannotMeasure(`${url}: page errors: ${errors.join('; ')}`);
}

/**
 * The chapter ids in reading order, from the chapters' registry (src/chapters/registry.ts) at
 * bench time, so that a new chapter is measured without touching the bench.
 */
export async function chapterIds(): Promise<string[]> {
  const file = resolve(ROOT, 'src/chapters/registry.ts');
  try {
    const { registry } = (await import(file)) as { registry?: { ids?: readonly string[] } };
    if (registry?.ids && registry.ids.length > 0) return [...registry.ids];
  } catch (error) {
    throw new CannotMeasure(`the chapter registry could not be read: ${String(error)}`);
  }
  throw new CannotMeasure(`no chapters found in ${file}`);
}

/**
 * The chapters whose manifest plays no angle (`plays: []`: the converter, the Euler chapter),
 * which draw a frame only when something changes: there is no playing rate to measure.
 */
export async function stillChapterIds(): Promise<Set<string>> {
  const file = resolve(ROOT, 'src/chapters/registry.ts');
  const { CHAPTERS } = (await import(file)) as {
    CHAPTERS?: readonly { id: string; plays?: readonly string[] }[];
  };
  return new Set((CHAPTERS ?? []).filter((c) => c.plays?.length === 0).map((c) => c.id));
}

/**
 * Runs a step's main and turns its outcome into the exit status bench.mjs expects:
 * 0 every budget met, 1 a budget missed, 2 could not measure.
 */
export function runStep(name: string, main: () => Promise<boolean>): void {
  main().then(
    (met) => {
      process.exitCode = met ? 0 : 1;
    },
    (error: unknown) => {
      const message = error instanceof Error ? error.message : String(error);
      console.error(`bench ${name}: could not measure: ${message}`);
      process.exitCode = 2;
    },
  );
}
