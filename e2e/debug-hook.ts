import type { Page } from '@playwright/test';

/** The page's read-only debug hook (src/scene/SceneCanvas.tsx), as the e2e tests see it. */
export interface DebugHook {
  memory(): { geometries: number; textures: number };
  render(): { frame: number; calls: number };
  nonFinite(): number;
  /** The colours of the visible objects' materials, as sorted distinct '#rrggbb'. */
  colours(): string[];
  pixelRatio(): number;
  /** The shader programs compiled so far, as `type:cache key`. */
  programs(): string[];
  /** Where the scene object of this name (a knob: "axis n of q") is drawn, in page pixels. */
  screenPoint(name: string): { x: number; y: number } | null;
  /**
   * Where the scene object of this name is, in the scene's drawn coordinates (those of its still
   * coordinate axes): "axis z" (the z label), "line n" (the tip of n's line), "tip p" (p's arrow).
   */
  worldPoint(name: string): { x: number; y: number; z: number } | null;
  /**
   * The arrow from the origin labelled `label` ("qp", "k′"): its tip and the origin in page
   * pixels, its length in scene units, and the pixels one unit across the line of sight spans.
   */
  arrowOnScreen(label: string): {
    tip: { x: number; y: number };
    origin: { x: number; y: number };
    length: number;
    pixelsPerUnit: number;
  } | null;
  /** The discs that the visible arrowheads, handles or dots cover on screen, in page pixels. */
  screenDiscs(
    kind: 'arrowhead' | 'handle' | 'marker',
  ): { name: string; x: number; y: number; r: number }[];
  /** The labels over the 3D view shown now, with their boxes in page pixels. */
  labelBoxes(): { text: string; x: number; y: number; width: number; height: number }[];
}

declare global {
  interface Window {
    __qgDebug?: DebugHook;
    __qgContexts?: number;
    /** WebGL contexts made on canvases outside the document (leaks.spec.ts). */
    __qgProbes?: WebGL2RenderingContext[];
  }
}

/**
 * Fails, saying why, when the page has no debug hook: it exists only in a build made with
 * VITE_QG_DEBUG=1 (dist-test/, from `npm run build` or `npm run build:test`), never in dist/.
 * Without this check a test that reads the hook would compare nothing with nothing and pass.
 */
export async function expectDebugHook(page: Page): Promise<void> {
  if (await page.evaluate(() => window.__qgDebug !== undefined)) return;
  throw new Error(
    'window.__qgDebug is missing: the e2e tests need the instrumented build (VITE_QG_DEBUG=1), ' +
      'from `npm run build:test` into dist-test/ (or QG_DIST).',
  );
}
