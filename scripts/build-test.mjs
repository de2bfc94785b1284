#!/usr/bin/env node
// Builds the instrumented site, the one the e2e tests run against: the same code as dist/, with
// the read-only debug hook window.__qgDebug turned on (VITE_QG_DEBUG=1).
//
//   node scripts/build-test.mjs              build it into dist-test/ (or $QG_DIST)
//   node scripts/build-test.mjs --if-stale   only when its index.html is missing, or older than
//                                            a source file (src/, index.html, build/, configs)
//
// `npm run build` builds it after dist/; `npm run test:e2e` reuses that build (--if-stale), so
// the e2e tests never build the site a second time.
import { spawnSync } from 'node:child_process';
import { readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(fileURLToPath(new URL('..', import.meta.url)));
const OUT_DIR = resolve(ROOT, process.env.QG_DIST ?? 'dist-test');
const SOURCES = [
  'src',
  'index.html',
  'build',
  'vite.config.ts',
  'package.json',
  'package-lock.json',
];

/** Newest modification time under `path` (a file or a directory tree), in ms; 0 if missing. */
function newestMtime(path) {
  const info = statSync(path, { throwIfNoEntry: false });
  if (!info) return 0;
  if (!info.isDirectory()) return info.mtimeMs;
  let newest = info.mtimeMs;
  for (const name of readdirSync(path)) newest = Math.max(newest, newestMtime(join(path, name)));
  return newest;
}

function isStale() {
  const built = statSync(join(OUT_DIR, 'index.html'), { throwIfNoEntry: false })?.mtimeMs;
  if (built === undefined) return true;
  return SOURCES.some((source) => newestMtime(resolve(ROOT, source)) > built);
}

if (process.argv.includes('--if-stale') && !isStale()) {
  console.log(`build-test: ${OUT_DIR} is up to date`);
  process.exit(0);
}

const vite = resolve(ROOT, 'node_modules/vite/bin/vite.js');
const args = [vite, 'build', '--outDir', OUT_DIR, '--emptyOutDir', '--logLevel', 'warn'];
console.log(`build-test: VITE_QG_DEBUG=1 vite build --outDir ${OUT_DIR}`);
const result = spawnSync(process.execPath, args, {
  cwd: ROOT,
  stdio: 'inherit',
  env: { ...process.env, VITE_QG_DEBUG: '1' },
});
process.exit(result.status ?? 1);
