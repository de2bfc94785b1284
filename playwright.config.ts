import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, chromiumExecutablePath } from './e2e/browser.mjs';

// End-to-end tests run against the BUILT site, served by scripts/serve-dist.mjs under a sub-path
// to prove that the relative Vite base (`./`) works. They use the instrumented build dist-test/
// (`npm run build` makes it beside dist/, or `npm run build:test` alone): the production code
// with the read-only debug hook window.__qgDebug turned on (VITE_QG_DEBUG=1).
const PORT = Number(process.env.QG_E2E_PORT ?? 4173);
const BASE_PATH = '/sub/path/';
const BASE_URL = `http://127.0.0.1:${PORT}${BASE_PATH}`;
const CI = !!process.env.CI;
// Several engineers (or helpers) can run e2e at once on one machine: each picks its own port,
// build folder and results folder with these variables.
const DIST = process.env.QG_DIST ?? 'dist-test';
const RESULTS = process.env.QG_RESULTS ?? 'test-results';

export default defineConfig({
  testDir: 'e2e',
  // Playwright empties outputDir at start-up: keep it in a sub-directory so that
  // test-results/unit.json (vitest) and test-results/e2e.json survive.
  outputDir: `${RESULTS}/playwright`,
  snapshotPathTemplate: '{testDir}/__screenshots__/{testFilePath}/{arg}{ext}',
  // CI never writes baselines; locally missing ones are written (and the test fails once).
  updateSnapshots: CI ? 'none' : 'missing',
  // Software WebGL (SwiftShader) on 2 cores is heavy: one worker keeps timings stable.
  workers: 1,
  fullyParallel: false,
  // No retries, locally or on CI: a flaky test should be visible (and counted) as a failure.
  retries: 0,
  forbidOnly: CI,
  timeout: 60_000,
  expect: {
    timeout: 10_000,
    toHaveScreenshot: { maxDiffPixelRatio: 0.02, animations: 'disabled' },
  },
  reporter: [['list'], ['json', { outputFile: `${RESULTS}/e2e.json` }]],
  use: {
    baseURL: BASE_URL,
    browserName: 'chromium',
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
    // The page follows the system's colour scheme (theme=auto): the specs and their screenshots
    // are of the dark theme; theme.spec.ts emulates light where it tests it.
    colorScheme: 'dark',
    locale: 'en-US',
    timezoneId: 'UTC',
    launchOptions: {
      executablePath: chromiumExecutablePath(),
      args: [...CHROMIUM_ARGS],
    },
    // Traces (DOM snapshots, network, console; no screencast, which is costly with software
    // WebGL) are kept for failed tests only: npx playwright show-trace test-results/.../trace.zip
    trace: { mode: 'retain-on-failure', screenshots: false },
    screenshot: 'only-on-failure',
  },
  webServer: {
    command: `node scripts/serve-dist.mjs --port ${PORT} --base ${BASE_PATH} --dir ${DIST}`,
    url: BASE_URL,
    reuseExistingServer: !CI,
    timeout: 30_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
