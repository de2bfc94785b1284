#!/usr/bin/env node
// Takes a PNG screenshot of a page with the same Chromium + flags as the e2e tests.
//
//   node scripts/screenshot.mjs <url-or-query> <out.png> [--width 1280] [--height 800]
//                               [--wait-ready] [--full-page] [--timeout 30000] [--dpr 1]
//
// <url-or-query>: an absolute http(s)/file URL is opened as-is. Anything else ('?ch=left',
// 'ch=left', './?ch=left', '' or '.') is resolved against the built site: dist/ is served on a
// free port under /sub/path/ (as in the e2e tests) for the duration of the screenshot.
// --wait-ready waits for <html data-ready="true"> (first WebGL frame drawn).
// Console errors and page errors are echoed to stderr.
import { mkdir } from 'node:fs/promises';
import { dirname, resolve } from 'node:path';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from '../e2e/browser.mjs';
import { startServer } from './serve-dist.mjs';

const BASE_PATH = '/sub/path/';
const USAGE =
  'usage: node scripts/screenshot.mjs <url-or-query> <out.png> [--width 1280] [--height 800] ' +
  '[--wait-ready] [--full-page] [--timeout 30000] [--dpr 1]';

function parseArgs(argv) {
  const options = {
    width: 1280,
    height: 800,
    waitReady: false,
    fullPage: false,
    timeout: 30_000,
    dpr: 1,
  };
  const positional = [];
  const number = (flag, raw) => {
    const n = Number(raw);
    if (raw === undefined || !Number.isFinite(n) || n <= 0) {
      throw new Error(`${flag} needs a positive number`);
    }
    return n;
  };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (!arg.startsWith('--')) {
      positional.push(arg);
      continue;
    }
    const [flag, inline] = arg.split(/=(.*)/s, 2);
    const value = () => inline ?? argv[++i];
    switch (flag) {
      case '--width':
        options.width = Math.round(number(flag, value()));
        break;
      case '--height':
        options.height = Math.round(number(flag, value()));
        break;
      case '--timeout':
        options.timeout = number(flag, value());
        break;
      case '--dpr':
        options.dpr = number(flag, value());
        break;
      case '--wait-ready':
        options.waitReady = true;
        break;
      case '--full-page':
        options.fullPage = true;
        break;
      case '--help':
        process.stdout.write(`${USAGE}\n`);
        process.exit(0);
        break;
      default:
        throw new Error(`unknown option ${flag}\n${USAGE}`);
    }
  }
  if (positional.length !== 2) throw new Error(USAGE);
  const [target, out] = positional;
  return { ...options, target, out };
}

/** '' | '.' | './' | '?a=b' | 'a=b' | './?a=b' | 'page.html?x' -> relative URL under the base. */
function relativeTarget(target) {
  if (target === '' || target === '.' || target === './') return './';
  if (target.startsWith('?') || target.startsWith('#')) return `./${target}`;
  if (target.startsWith('./')) return target;
  if (/^[\w.~%-]+=/.test(target)) return `./?${target}`;
  return `./${target.replace(/^\/+/, '')}`;
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  const out = resolve(options.out);
  const isAbsoluteUrl = /^(https?|file):/i.test(options.target);

  let server;
  let browser;
  try {
    let url = options.target;
    if (!isAbsoluteUrl) {
      server = await startServer({ port: 0, base: BASE_PATH, quiet: true });
      url = new URL(relativeTarget(options.target), server.url).href;
    }
    const found = findChromium();
    browser = await chromium.launch({
      executablePath: found.path,
      args: [...CHROMIUM_ARGS],
      headless: true,
    });
    const page = await browser.newPage({
      viewport: { width: options.width, height: options.height },
      deviceScaleFactor: options.dpr,
    });
    page.on('console', (msg) => {
      if (msg.type() === 'error') process.stderr.write(`console.error: ${msg.text()}\n`);
    });
    page.on('pageerror', (error) => process.stderr.write(`pageerror: ${error.message}\n`));

    const response = await page.goto(url, { waitUntil: 'load', timeout: options.timeout });
    if (response && !response.ok()) {
      throw new Error(`GET ${url} -> HTTP ${response.status()}`);
    }
    if (options.waitReady) {
      await page
        .waitForFunction(() => document.documentElement.dataset.ready === 'true', null, {
          timeout: options.timeout,
        })
        .catch((error) => {
          throw new Error(
            `<html data-ready="true"> not set within ${options.timeout} ms: ${error.message}`,
          );
        });
    }
    // Let pending frames paint before capturing.
    await page.evaluate(
      () => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))),
    );
    await mkdir(dirname(out), { recursive: true });
    await page.screenshot({ path: out, type: 'png', fullPage: options.fullPage });
    process.stdout.write(
      `wrote ${out} (${options.width}x${options.height}` +
        `${options.dpr === 1 ? '' : ` @${options.dpr}x`}) from ${url}\n`,
    );
  } finally {
    await browser?.close();
    await server?.close();
  }
}

main().catch((error) => {
  process.stderr.write(`screenshot: ${error?.message ?? error}\n`);
  process.exit(1);
});
