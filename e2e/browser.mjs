// Chromium discovery shared by playwright.config.ts and scripts/screenshot.mjs.
// Plain ESM (not TypeScript) so that `node scripts/*.mjs` can import it on Node 20 without a
// loader; types live in ./browser.d.mts.
import { accessSync, constants, readFileSync } from 'node:fs';
import { chromium } from '@playwright/test';

/** Debian ships /usr/bin/chromium as a shell wrapper around this binary. */
const DEBIAN_BINARY = '/usr/lib/chromium/chromium';
const DEBIAN_WRAPPER = '/usr/bin/chromium';

/**
 * Flags for headless Chromium on a GPU-less, network-less Linux box (as root).
 * Software WebGL via SwiftShader; no background network chatter. Headless Chromium 156 still
 * builds the omnibox's WebUI popup in a renderer of its own, which nobody can see and which
 * keeps a third of a core busy for seconds after launch; the two features below leave it out,
 * so that it neither slows the page under test nor skews a timing.
 */
export const CHROMIUM_ARGS = Object.freeze([
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
  '--disable-features=WebUIOmniboxPopup,WebUIOmniboxAimPopup',
]);

export const INSTALL_HINT =
  'Install one with `apt-get update && apt-get install -y chromium` (Debian/Ubuntu), ' +
  'or point QG_CHROMIUM (or PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH) at a Chromium/Chrome binary. ' +
  '(`npx playwright install chromium` also works on machines with network access.)';

function isExecutable(path) {
  try {
    accessSync(path, constants.X_OK);
    return true;
  } catch {
    return false;
  }
}

function isShellScript(path) {
  try {
    return readFileSync(path, { encoding: 'latin1' }).startsWith('#!');
  } catch {
    return false;
  }
}

/**
 * Finds a Chromium executable, in this order:
 *   1. $QG_CHROMIUM, then $PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH (taken literally; an error if the
 *      path is not an executable file);
 *   2. Debian's /usr/bin/chromium — resolved to the real binary /usr/lib/chromium/chromium when
 *      /usr/bin/chromium is Debian's launcher script, because that script adds its own flags
 *      (--enable-gpu-rasterization, --load-extension, ...) and prints shell noise;
 *   3. Playwright's bundled Chromium, if `chromium.executablePath()` exists on disk.
 * Throws an Error explaining how to install one if none is found.
 *
 * @returns {{ path: string, source: string }}
 */
export function findChromium(env = process.env) {
  for (const name of ['QG_CHROMIUM', 'PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH']) {
    const value = env[name];
    if (value) {
      if (!isExecutable(value)) {
        throw new Error(`${name}=${value} is not an executable file. ${INSTALL_HINT}`);
      }
      return { path: value, source: name };
    }
  }
  if (isExecutable(DEBIAN_WRAPPER)) {
    if (isShellScript(DEBIAN_WRAPPER) && isExecutable(DEBIAN_BINARY)) {
      return { path: DEBIAN_BINARY, source: `${DEBIAN_WRAPPER} (Debian launcher script)` };
    }
    return { path: DEBIAN_WRAPPER, source: DEBIAN_WRAPPER };
  }
  let bundled = '';
  try {
    bundled = chromium.executablePath();
  } catch {
    // Playwright throws when it knows no browser for this platform; fall through.
  }
  if (bundled && isExecutable(bundled)) {
    return { path: bundled, source: 'Playwright bundled chromium' };
  }
  throw new Error(
    `No Chromium found (checked $QG_CHROMIUM, $PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH, ` +
      `${DEBIAN_WRAPPER}${bundled ? `, ${bundled}` : ''}). ${INSTALL_HINT}`,
  );
}

/** Path of the Chromium executable to launch (see findChromium). */
export function chromiumExecutablePath(env = process.env) {
  return findChromium(env).path;
}

/** `launchOptions` for Playwright: discovered executable + CHROMIUM_ARGS. */
export function chromiumLaunchOptions(env = process.env) {
  return { executablePath: chromiumExecutablePath(env), args: [...CHROMIUM_ARGS] };
}
