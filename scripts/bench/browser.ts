/**
 * What the browser benchmarks (first-frame, fps, latency) share: a private build of the app,
 * a local server for it, Debian's Chromium with software WebGL, and the list of chapters.
 */
import { spawnSync } from 'node:child_process';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { type Browser, type BrowserContext, chromium, type Page } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from '../../e2e/browser.mjs';
import { startServer } from '../serve-dist.mjs';
import { ROOT } from './harness';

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
 * The app is built into a directory of its own, not dist/: `vite build` empties its outDir
 * first, and other people's e2e runs serve dist/ while this runs.
 */
export const APP_DIST = resolve(ROOT, 'bench-results', 'app-dist');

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
 * Builds the app into APP_DIST with the project's own vite.config.ts. Unless `always`, only
 * when the build is missing or older than its sources, so `--only fps` never measures stale code.
 * Type checking is left to `npm run build`: a benchmark measures what the bundler makes.
 */
export function buildApp(always = false): string {
  const sources = ['src', 'index.html', 'vite.config.ts', 'package.json', 'package-lock.json'];
  const built = statSync(join(APP_DIST, 'index.html'), { throwIfNoEntry: false })?.mtimeMs ?? 0;
  const stale = sources.some((s) => newestMtime(resolve(ROOT, s)) > built);
  if (!always && !stale) return APP_DIST;
  const vite = resolve(ROOT, 'node_modules/vite/bin/vite.js');
  const args = [vite, 'build', '--outDir', APP_DIST, '--emptyOutDir', '--logLevel', 'warn'];
  console.log(`building the app: vite build --outDir ${APP_DIST}`);
  // VITE_QG_DEBUG=1: the benchmarks read the debug hook window.__qgDebug, as dist-test/ has it.
  const env = { ...process.env, VITE_QG_DEBUG: '1' };
  const result = spawnSync(process.execPath, args, { cwd: ROOT, stdio: 'inherit', env });
  if (result.status !== 0) throw new CannotMeasure(`vite build failed (exit ${result.status})`);
  return APP_DIST;
}

export interface Served {
  /** The site's root URL, ending in '/'. */
  readonly url: string;
  readonly close: () => Promise<void>;
}

/** Serves a built directory on a free local port, under BASE_PATH. */
export async function serve(dir: string): Promise<Served> {
  return startServer({ port: 0, base: BASE_PATH, dir, quiet: true });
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

/**
 * Opens `url` and waits for <html data-ready="true"> (the first WebGL frame is drawn).
 * A page error makes the figures meaningless, so it is raised rather than measured around.
 */
export async function openReady(page: Page, url: string, timeoutMs = 30_000): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(url, { waitUntil: 'load' });
  try {
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', null, {
      timeout: timeoutMs,
    });
  } catch {
    throw new CannotMeasure(`${url} never became ready; page errors: ${errors.join('; ') || '–'}`);
  }
  if (errors.length > 0) throw new CannotMeasure(`${url}: page errors: ${errors.join('; ')}`);
}

/**
 * The chapter ids, read from src/state/store.ts at bench time so that new chapters are measured
 * without touching the bench. Importing the module is authoritative; if it cannot be imported
 * in Node (say it starts touching `window`), the literal list is parsed out of the source.
 */
export async function chapterIds(): Promise<string[]> {
  const file = resolve(ROOT, 'src/state/store.ts');
  try {
    const store = (await import(file)) as { CHAPTER_IDS?: readonly string[] };
    if (Array.isArray(store.CHAPTER_IDS) && store.CHAPTER_IDS.length > 0) {
      return [...store.CHAPTER_IDS];
    }
  } catch {
    // Fall through to parsing the source.
  }
  const match = /export\s+const\s+CHAPTER_IDS\s*=\s*\[([^\]]*)\]/.exec(readFileSync(file, 'utf8'));
  const ids = [...(match?.[1] ?? '').matchAll(/['"`]([\w-]+)['"`]/g)].map((m) => m[1] as string);
  if (ids.length === 0) throw new CannotMeasure(`no CHAPTER_IDS found in ${file}`);
  return ids;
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
