import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { filesWithDebugHook, headersProblem } from '../../scripts/check-dist.mjs';

const made: string[] = [];

/** A throw-away build folder holding `files` (path → content). */
function build(files: Record<string, string>): string {
  const dir = mkdtempSync(join(tmpdir(), 'qg-check-dist-'));
  made.push(dir);
  for (const [path, content] of Object.entries(files)) {
    mkdirSync(join(dir, path, '..'), { recursive: true });
    writeFileSync(join(dir, path), content);
  }
  return dir;
}

afterEach(() => {
  for (const dir of made.splice(0)) rmSync(dir, { recursive: true, force: true });
});

describe('scripts/check-dist.mjs', () => {
  it('passes a build whose scripts never mention the hook', () => {
    const dir = build({ 'index.html': '<script src="assets/a.js">', 'assets/a.js': 'run()' });
    expect(filesWithDebugHook(dir)).toEqual([]);
  });

  it('names every script or page that mentions the hook, in any folder', () => {
    const dir = build({
      'index.html': '<p>',
      'sw.js': 'self.__qgDebug = 1',
      'assets/a.js': 'run()',
      'assets/b.js': 'Object.defineProperty(window,"__qgDebug",{})',
      'assets/b.css': '.__qgDebug{}',
    });
    expect(filesWithDebugHook(dir).sort()).toEqual([join('assets', 'b.js'), 'sw.js']);
  });

  it('refuses a folder without any script, so an empty build is not called clean', () => {
    expect(() => filesWithDebugHook(build({ 'index.html': '<p>' }))).toThrow(/no JavaScript/);
  });
});

describe('scripts/check-dist.mjs, the host headers', () => {
  const CSP = "default-src 'self'; style-src 'self'";
  const page = `<meta http-equiv="Content-Security-Policy" content="${CSP}" />`;

  it('accepts a _headers file that sends the page’s policy with frame-ancestors', () => {
    const dir = build({
      'index.html': page,
      _headers: `/*\n  Content-Security-Policy: ${CSP}; frame-ancestors *\n`,
    });
    expect(headersProblem(dir)).toBeNull();
  });

  it('says what is wrong with a missing _headers, or one whose policy differs', () => {
    expect(headersProblem(build({ 'index.html': page }))).toMatch(/no _headers/);
    const other = build({
      'index.html': page,
      _headers: '/*\n  Content-Security-Policy: default-src *; frame-ancestors *\n',
    });
    expect(headersProblem(other)).toMatch(/differs/);
    const unframed = build({
      'index.html': page,
      _headers: `/*\n  Content-Security-Policy: ${CSP}\n`,
    });
    expect(headersProblem(unframed)).toMatch(/frame-ancestors/);
  });
});
