// Types for ./browser.mjs (kept as plain ESM so Node scripts can import it without a loader).

/** Flags for headless Chromium with software (SwiftShader) WebGL and no background networking. */
export declare const CHROMIUM_ARGS: readonly string[];

/** Human-readable instructions for installing a Chromium. */
export declare const INSTALL_HINT: string;

export interface FoundChromium {
  /** Executable to pass as `launchOptions.executablePath`. */
  path: string;
  /** Where it was found (env var name, /usr/bin/chromium, or Playwright bundled). */
  source: string;
}

/**
 * $QG_CHROMIUM, then $PLAYWRIGHT_CHROMIUM_EXECUTABLE_PATH, then /usr/bin/chromium, then
 * Playwright's bundled Chromium. Throws (with install instructions) if none exists.
 */
export declare function findChromium(env?: NodeJS.ProcessEnv): FoundChromium;

export declare function chromiumExecutablePath(env?: NodeJS.ProcessEnv): string;

export declare function chromiumLaunchOptions(env?: NodeJS.ProcessEnv): {
  executablePath: string;
  args: string[];
};
