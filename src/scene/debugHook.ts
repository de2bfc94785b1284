/**
 * `window.__qgDebug`, a read-only window into the renderer for the e2e tests and the bench
 * (e2e/debug-hook.ts describes it). It exists only in builds made with VITE_QG_DEBUG=1: main.tsx
 * installs it at start, so it is there on every page. It reads the renderer through the probe
 * that the canvas hands it when it mounts (DebugHook.tsx, ./debugProbe.ts); this file imports
 * no three.js, so that the page's first script does not carry it. Before a canvas is mounted (a
 * 2D chapter, the welcome page) it reports what is true of a page without a scene: nothing
 * allocated, nothing drawn.
 */
import type { DebugProbe } from './debugProbe';

const NO_SCENE: DebugProbe = {
  memory: () => ({ geometries: 0, textures: 0 }),
  render: () => ({ frame: 0, calls: 0 }),
  programs: () => [],
  pixelRatio: () => window.devicePixelRatio,
  nonFinite: () => 0,
  colours: () => [],
  screenPoint: () => null,
  worldPoint: () => null,
  arrowOnScreen: () => null,
  screenDiscs: () => [],
  labelBoxes: () => [],
};

let probe: DebugProbe = NO_SCENE;

/** Called by the canvas with its probe when it mounts, and with null when it unmounts. */
export function setDebugProbe(next: DebugProbe | null): void {
  probe = next ?? NO_SCENE;
}

/** Defines `window.__qgDebug` (once): each call asks the probe of the canvas mounted then. */
export function installDebugHook(): void {
  const hook: DebugProbe = {
    memory: () => probe.memory(),
    render: () => probe.render(),
    programs: () => probe.programs(),
    pixelRatio: () => probe.pixelRatio(),
    nonFinite: () => probe.nonFinite(),
    colours: () => probe.colours(),
    screenPoint: (name) => probe.screenPoint(name),
    worldPoint: (name) => probe.worldPoint(name),
    arrowOnScreen: (name) => probe.arrowOnScreen(name),
    screenDiscs: (kind) => probe.screenDiscs(kind),
    labelBoxes: () => probe.labelBoxes(),
  };
  Object.defineProperty(window, '__qgDebug', { value: Object.freeze(hook), configurable: true });
}
