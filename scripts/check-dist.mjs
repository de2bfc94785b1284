#!/usr/bin/env node
// Fails the production build if it carries the test hook: no script or page under dist/ may
// contain "__qgDebug", which only a build with VITE_QG_DEBUG=1 (dist-test/) has. It also checks
// the host headers file `_headers` (build/offline.ts writes it): it must send the page's own
// Content-Security-Policy, with the frame-ancestors that a <meta> tag cannot set.
//
//   node scripts/check-dist.mjs [dir]     default dir: dist
//
// `npm run build` runs it right after the production build. Also importable:
// `filesWithDebugHook(dir)` lists the offending files (tests/scripts/checkDist.test.ts).
import { existsSync, readdirSync, readFileSync } from 'node:fs';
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

/**
 * What is wrong with `dir`'s host headers file, or null: it must exist, and its
 * Content-Security-Policy must be the one index.html carries, followed by frame-ancestors.
 */
export function headersProblem(dir) {
  const headers = join(dir, '_headers');
  if (!existsSync(headers)) return `check-dist: ${dir} has no _headers file`;
  const meta = /http-equiv="Content-Security-Policy" content="([^"]*)"/.exec(
    readFileSync(join(dir, 'index.html'), 'utf8'),
  );
  const sent = /^\s*Content-Security-Policy:\s*(.*)$/m.exec(readFileSync(headers, 'utf8'));
  const policy = sent?.[1]?.trim() ?? '';
  if (!policy.includes('frame-ancestors'))
    return 'check-dist: _headers sends no frame-ancestors in its Content-Security-Policy';
  if (!meta || policy.replace(/;\s*frame-ancestors[^;]*$/, '') !== meta[1])
    return "check-dist: _headers's Content-Security-Policy differs from index.html's";
  return null;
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
    const problem = headersProblem(dir);
    if (problem) {
      console.error(problem);
      process.exit(1);
    }
    console.log(`check-dist: ${relative(ROOT, dir) || dir} has no ${DEBUG_HOOK}; _headers agrees`);
  } catch (error) {
    console.error(error instanceof Error ? error.message : error);
    process.exit(1);
  }
}
