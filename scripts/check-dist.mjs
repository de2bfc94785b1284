#!/usr/bin/env node
// Fails the production build if it carries the test hook: no script or page under dist/ may
// contain "__qgDebug", which only a build with VITE_QG_DEBUG=1 (dist-test/) has.
//
//   node scripts/check-dist.mjs [dir]     default dir: dist
//
// `npm run build` runs it right after the production build. Also importable:
// `filesWithDebugHook(dir)` lists the offending files (tests/scripts/checkDist.test.ts).
import { readdirSync, readFileSync } from 'node:fs';
import { extname, join, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const ROOT = resolve(fileURLToPath(new URL('..', import.meta.url)));
export const DEBUG_HOOK = '__qgDebug';
const CHECKED = new Set(['.js', '.mjs', '.html']);

/** Every file under `dir` whose extension is checked, as absolute paths. */
function checkedFiles(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return checkedFiles(path);
    return CHECKED.has(extname(entry.name)) ? [path] : [];
  });
}

/**
 * The scripts and pages under `dir` that mention the debug hook, relative to `dir`. Throws when
 * `dir` holds no script at all: an empty or missing build must not pass as a clean one.
 */
export function filesWithDebugHook(dir) {
  const files = checkedFiles(dir);
  if (!files.some((file) => extname(file) !== '.html')) {
    throw new Error(`check-dist: ${dir} holds no JavaScript; is it a build?`);
  }
  return files
    .filter((file) => readFileSync(file, 'utf8').includes(DEBUG_HOOK))
    .map((file) => relative(dir, file));
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href) {
  const dir = resolve(ROOT, process.argv[2] ?? 'dist');
  try {
    const found = filesWithDebugHook(dir);
    if (found.length > 0) {
      console.error(
        `check-dist: the production build carries the test hook ${DEBUG_HOOK} in:\n` +
          found.map((file) => `  ${file}`).join('\n') +
          '\nIt must exist only when VITE_QG_DEBUG=1 (npm run build:test).',
      );
      process.exit(1);
    }
    console.log(`check-dist: ${relative(ROOT, dir) || dir} has no ${DEBUG_HOOK}`);
  } catch (error) {
    console.error(error instanceof Error ? error.message : error);
    process.exit(1);
  }
}
