/**
 * `npm run bench -- --only bundle`: how much JavaScript a first visit downloads, gzipped.
 * DESIGN.md, Budgets: first-load JavaScript ≤ 350 KB gzip; chapters and KaTeX load lazily.
 *
 * First-load = what the built index.html makes the browser fetch before the app can run: the
 * entry <script type="module">, every <link rel="modulepreload">, and (as a cross-check, in case
 * a static import was not preloaded) every chunk those import statically. Everything else in
 * assets/ is lazy. Sizes are gzip level 9 (what a server's static compression typically gives);
 * KB here is KiB, 1024 bytes, so the budget is 350 × 1024 = 358 400 bytes.
 * Exits 1 when the budget is missed, 2 when it could not measure.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { extname, join, relative, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { buildApp, runStep } from './browser';
import { printTable, writeResults } from './harness';

const BUDGET_KIB = 350;
const KIB = 1024;

type Kind = 'entry' | 'preload' | 'static import' | 'lazy';

interface Chunk {
  readonly file: string;
  readonly bytes: number;
  readonly gzipBytes: number;
  kind: Kind;
}

/** Tags named `tag` in `html`, each as its source text up to `>`. */
const tags = (html: string, tag: string) =>
  [...html.matchAll(new RegExp(`<${tag}\\b[^>]*>`, 'gi'))].map((m) => m[0]);

/** The value of attribute `name` in one tag's source text, if it has one. */
const attribute = (tag: string, name: string) =>
  new RegExp(`\\b${name}\\s*=\\s*["']([^"']+)["']`, 'i').exec(tag)?.[1];

/** src of every <script type="module" src> (the entries); inline and classic ones are skipped. */
const moduleScripts = (html: string) =>
  tags(html, 'script')
    .filter((t) => attribute(t, 'type') === 'module')
    .map((t) => attribute(t, 'src'))
    .filter((src): src is string => src !== undefined);

/** href of every <link rel="modulepreload">: chunks fetched up front, alongside the entry. */
const modulePreloads = (html: string) =>
  tags(html, 'link')
    .filter((t) => (attribute(t, 'rel') ?? '').split(/\s+/).includes('modulepreload'))
    .map((t) => attribute(t, 'href'))
    .filter((href): href is string => href !== undefined);

/**
 * Relative chunks a module imports statically: `import … from "./x.js"` and `import "./x.js"`.
 * Dynamic `import("./x.js")` does not match: after `import` comes `(`, not a quote or a binding.
 */
function staticImports(code: string): string[] {
  const pattern = /\bimport\s*(?:[\w$*{}\s,]+?\s*from\s*)?["'](\.{1,2}\/[^"']+)["']/g;
  return [...code.matchAll(pattern)].map((m) => m[1] as string);
}

const gzipSize = (data: Buffer) => gzipSync(data, { level: 9 }).length;
const kib = (bytes: number) => (bytes / KIB).toFixed(1);

async function main(): Promise<boolean> {
  // Always rebuilt: the bundle is the thing measured, so it must be today's.
  const dist = buildApp(true);
  const html = readFileSync(join(dist, 'index.html'), 'utf8');
  const assets = join(dist, 'assets');
  const files = readdirSync(assets).sort();
  const chunks = new Map<string, Chunk>();
  for (const name of files) {
    const data = readFileSync(join(assets, name));
    chunks.set(resolve(assets, name), {
      file: `assets/${name}`,
      bytes: data.length,
      gzipBytes: gzipSize(data),
      kind: 'lazy',
    });
  }
  const toPath = (href: string) => resolve(dist, href.replace(/^\//, ''));
  const entries = moduleScripts(html).map(toPath);
  if (entries.length === 0) throw new Error('no <script type="module" src> in index.html');
  const preloads = modulePreloads(html);
  for (const path of entries) {
    const chunk = chunks.get(path);
    if (!chunk) throw new Error(`entry ${relative(dist, path)} is not in assets/`);
    chunk.kind = 'entry';
  }
  for (const path of preloads.map(toPath)) {
    const chunk = chunks.get(path);
    if (chunk && chunk.kind === 'lazy') chunk.kind = 'preload';
  }
  // Cross-check: walk static imports from the entries; anything reached is first-load too.
  const queue = [...entries];
  const seen = new Set(queue);
  while (queue.length > 0) {
    const from = queue.pop() as string;
    for (const spec of staticImports(readFileSync(from, 'utf8'))) {
      const path = resolve(from, '..', spec);
      if (seen.has(path)) continue;
      seen.add(path);
      queue.push(path);
      const chunk = chunks.get(path);
      if (chunk && chunk.kind === 'lazy') chunk.kind = 'static import';
    }
  }

  const all = [...chunks.values()];
  const js = all.filter((c) => ['.js', '.mjs'].includes(extname(c.file)));
  const css = all.filter((c) => extname(c.file) === '.css');
  const firstLoad = js.filter((c) => c.kind !== 'lazy');
  const firstLoadGzip = firstLoad.reduce((s, c) => s + c.gzipBytes, 0);
  const lazyGzip = js.filter((c) => c.kind === 'lazy').reduce((s, c) => s + c.gzipBytes, 0);
  const cssGzip = css.reduce((s, c) => s + c.gzipBytes, 0);
  const met = firstLoadGzip <= BUDGET_KIB * KIB;

  console.log(`Chunks in ${relative(process.cwd(), assets)} (KiB = 1024 bytes; gzip level 9)`);
  printTable(
    ['chunk', 'loads', 'raw KiB', 'gzip KiB'],
    [...js, ...css]
      .sort((a, b) => Number(a.kind === 'lazy') - Number(b.kind === 'lazy') || b.bytes - a.bytes)
      .map((c) => [
        c.file,
        extname(c.file) === '.css' ? 'css' : c.kind,
        kib(c.bytes),
        kib(c.gzipBytes),
      ]),
  );
  if (firstLoad.some((c) => c.kind === 'static import')) {
    console.log(
      '\nNOTE: some statically imported chunks are not modulepreloaded (counted anyway).',
    );
  }
  console.log('');
  const kB = (bytes: number) => (bytes / 1000).toFixed(1);
  printTable(
    ['figure', 'gzip KiB', 'gzip kB (1000)', 'budget', 'result'],
    [
      [
        'first-load JS',
        kib(firstLoadGzip),
        kB(firstLoadGzip),
        `≤ ${BUDGET_KIB} KiB`,
        met ? 'PASS' : 'FAIL',
      ],
      ['lazy JS (all chunks)', kib(lazyGzip), kB(lazyGzip), '–', 'info'],
      ['CSS', kib(cssGzip), kB(cssGzip), '–', 'info'],
    ],
  );
  const file = writeResults('bundle', {
    bench: 'bundle',
    date: new Date().toISOString(),
    unit: 'bytes (KiB = 1024)',
    gzipLevel: 9,
    budgetBytes: BUDGET_KIB * KIB,
    firstLoadJsGzipBytes: firstLoadGzip,
    lazyJsGzipBytes: lazyGzip,
    cssGzipBytes: cssGzip,
    chunks: all,
    pass: met,
  });
  console.log(`\nWrote ${file}`);
  return met;
}

runStep('bundle', main);
