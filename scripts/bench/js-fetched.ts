/**
 * `npm run bench -- --only js-fetched`: the JavaScript a first visit fetches, gzip, as the
 * browser fetched it. DESIGN.md, Budgets: the JavaScript fetched before the first frame, and
 * over the whole first visit, are both reported; the README's budget for first-load JavaScript
 * (≤ 350 KiB) holds what index.html itself names (its module script and modulepreloads).
 *
 * One load of the site's bare URL in a fresh browser context (empty cache, no service worker),
 * every request of the page and of its service worker recorded. "Before the first frame" is
 * every script that finished arriving before <html data-ready="true"> was set; "the whole first
 * visit" waits until the network has been idle for IDLE_MS after it (KaTeX and any other lazy
 * chunk come after the first frame). Sizes are the encoded bodies as they crossed the network:
 * the bench serves the build gzipped (level 9) as a static host does (./static-host.ts); a
 * response that came uncompressed is counted as the gzip of its file. The service worker then
 * precaches the whole build for offline use: the JavaScript only it fetched is reported apart.
 * KiB are 1024 bytes.
 * Exits 1 when the budget is missed, 2 when it could not measure.
 */
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { Request } from '@playwright/test';
import {
  buildApp,
  CannotMeasure,
  launchChromium,
  newContext,
  openReady,
  runStep,
  serve,
} from './browser';
import { printTable, writeResults } from './harness';
import { readReady, stampReady } from './ready-stamp';
import { type Chunk, contents, indexHtmlScripts, timeline } from './requests';

const BUDGET_KIB = 350;
const KIB = 1024;
/** The network counts as idle once nothing has been in flight for this long. */
const IDLE_MS = 2000;
/** Chunks listed by name, largest first; the rest are summed in one row. */
const LISTED = 12;

const sum = (chunks: readonly Chunk[]) => chunks.reduce((s, c) => s + c.gzipBytes, 0);
const kib = (bytes: number) => (bytes / KIB).toFixed(1);
const kB = (bytes: number) => (bytes / 1000).toFixed(1);

/** Gzip size of a fetched script: as it came if it came compressed, else that of its file. */
async function measureChunk(request: Request, dir: string, base: string): Promise<Chunk> {
  const path = new URL(request.url()).pathname.slice(base.length);
  const response = await request.response();
  const encoded = await response?.headerValue('content-encoding');
  const data = readFileSync(join(dir, path));
  // The worker's own script is fetched by the browser, which reports no size for it (0).
  const sent = encoded ? (await request.sizes()).responseBodySize : 0;
  const gzipBytes = sent > 0 ? sent : gzipSync(data, { level: 9 }).length;
  return { file: path, rawBytes: data.length, gzipBytes, contents: contents(data.toString()) };
}

async function main(): Promise<boolean> {
  const dir = buildApp();
  const site = await serve(dir);
  const base = new URL(site.url).pathname;
  const browser = await launchChromium();
  try {
    const context = await newContext(browser);
    await context.addInitScript(stampReady);
    const network = timeline(context);
    const page = await context.newPage();
    await openReady(page, site.url);
    const ready = await readReady(page);
    await network.idle(IDLE_MS, 60_000);
    const isScript = (r: Request) => r.resourceType() === 'script' || r.url().endsWith('.js');
    const byPage = network.finished.filter((f) => !f.byWorker && isScript(f.request));
    const byWorker = network.finished.filter((f) => f.byWorker && isScript(f.request));
    if (byPage.length === 0) throw new CannotMeasure('the page fetched no script');
    const before = new Map<string, Chunk>();
    const after = new Map<string, Chunk>();
    const workerOnly = new Map<string, Chunk>();
    for (const f of byPage) {
      const chunk = await measureChunk(f.request, dir, base);
      (f.finishedEpochMs <= ready.readyEpochMs ? before : after).set(chunk.file, chunk);
    }
    for (const f of byWorker) {
      const chunk = await measureChunk(f.request, dir, base);
      if (!before.has(chunk.file) && !after.has(chunk.file)) workerOnly.set(chunk.file, chunk);
    }
    await context.close();
    return report({ before, after, workerOnly, dir, readyMs: ready.readyMs, url: site.url });
  } finally {
    await browser.close();
    await site.close();
  }
}

interface Fetched {
  readonly before: ReadonlyMap<string, Chunk>;
  readonly after: ReadonlyMap<string, Chunk>;
  readonly workerOnly: ReadonlyMap<string, Chunk>;
  readonly dir: string;
  readonly readyMs: number;
  readonly url: string;
}

function report({ before, after, workerOnly, dir, readyMs, url }: Fetched): boolean {
  const upFrontFiles = indexHtmlScripts(readFileSync(join(dir, 'index.html'), 'utf8'));
  const missing = upFrontFiles.filter((file) => !before.has(file));
  if (missing.length > 0) throw new CannotMeasure(`not fetched before ready: ${missing}`);
  const upFront = upFrontFiles.map((file) => before.get(file) as Chunk);
  const firstFrame = [...before.values()];
  const visit = [...firstFrame, ...after.values()];
  const worker = [...workerOnly.values()];
  const met = sum(upFront) <= BUDGET_KIB * KIB;

  const when = (file: string) =>
    before.has(file) ? 'before frame' : after.has(file) ? 'after frame' : 'worker only';
  const all = [...visit, ...worker].sort((a, b) => b.gzipBytes - a.gzipBytes);
  const rest = all.slice(LISTED);
  console.log(`${url}: first visit, first frame at ${readyMs.toFixed(0)} ms (gzip level 9)`);
  printTable(
    ['chunk', 'contains', 'fetched', 'raw KiB', 'gzip KiB'],
    [
      ...all.slice(0, LISTED).map((c) => {
        const label = upFrontFiles.includes(c.file) ? 'index.html' : when(c.file);
        return [c.file, c.contents, label, kib(c.rawBytes), kib(c.gzipBytes)];
      }),
      ...(rest.length > 0 ? [[`${rest.length} more`, '', '', '', kib(sum(rest))]] : []),
    ],
  );
  console.log('');
  const row = (figure: string, chunks: readonly Chunk[], budget: string, result: string) => [
    figure,
    String(chunks.length),
    kib(sum(chunks)),
    kB(sum(chunks)),
    budget,
    result,
  ];
  printTable(
    ['figure', 'scripts', 'gzip KiB', 'gzip kB', 'budget', 'result'],
    [
      row('named by index.html', upFront, `≤ ${BUDGET_KIB} KiB`, met ? 'PASS' : 'FAIL'),
      row('JS before the first frame', firstFrame, '–', 'info'),
      row('JS over the first visit', visit, '–', 'info'),
      row('JS only the worker precaches', worker, '–', 'info'),
    ],
  );
  const file = writeResults('js-fetched', {
    bench: 'js-fetched',
    date: new Date().toISOString(),
    loadAverage: loadavg(),
    unit: 'bytes (KiB = 1024)',
    gzipLevel: 9,
    budgetBytes: BUDGET_KIB * KIB,
    readyMs,
    indexHtmlGzipBytes: sum(upFront),
    beforeFirstFrameGzipBytes: sum(firstFrame),
    firstVisitGzipBytes: sum(visit),
    workerOnlyGzipBytes: sum(worker),
    chunks: all.map((c) => ({ ...c, fetched: when(c.file) })),
    pass: met,
  });
  const load = loadavg()
    .map((l) => l.toFixed(2))
    .join(' ');
  console.log(`\nWrote ${file} (load average ${load})`);
  return met;
}

runStep('js-fetched', main);
