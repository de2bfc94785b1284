/**
 * The state as the DOM shows it while time runs. Readouts, sliders, words, formulas and the 2D
 * figures read a playing angle here, and only here: `useLiveState(selector)`.
 *
 * At rest it is the store itself, change for change: a slider drag updates every number and
 * every 2D figure at once. While an angle plays the playhead (playhead.ts) moves on every frame,
 * but the DOM is shown its value at most once every LIVE_DOM_INTERVAL_MS, and at once whenever
 * the store is written (the user acted, or playback paused). The 3D scene never reads this: it
 * follows the playhead in every frame (scene/useSceneUpdate.ts).
 */
import { useSyncExternalStore } from 'react';
import { subscribePlayhead, withPlayhead } from './playhead';
import { type AppState, useStore } from './store';

/**
 * While an angle plays, the DOM is shown the live state at most this often (4 times a second).
 * A number that changes faster cannot be read. Each update re-renders the panel, typesets the
 * formulas on screen whose numbers changed (KaTeX, 1–5 ms each) and lays the page out again:
 * a few milliseconds, enough to make one frame of software-rendered WebGL miss its vsync. At
 * 4 updates a second the scene keeps at least 56 of its 60 frames even then, within the
 * 55 frames/s budget in its heaviest chapters (DESIGN.md, Budgets); at 10 a second it would not.
 */
export const LIVE_DOM_INTERVAL_MS = 250;

let shown: AppState = withPlayhead(useStore.getState());
let shownAt = Number.NEGATIVE_INFINITY;
const listeners = new Set<() => void>();

function show(state: AppState, at: number): void {
  shown = state;
  shownAt = at;
  for (const listener of listeners) listener();
}

// Whatever the user did is shown at once, with the playing angles where they are now.
useStore.subscribe((state) => show(withPlayhead(state), performance.now()));
subscribePlayhead(() => {
  const at = performance.now();
  if (at - shownAt >= LIVE_DOM_INTERVAL_MS) show(withPlayhead(useStore.getState()), at);
});

function subscribe(listener: () => void): () => void {
  listeners.add(listener);
  return () => {
    listeners.delete(listener);
  };
}

/** The state the DOM shows now: the store at rest, the calm copy of the live state in play. */
export function liveSnapshot(): AppState {
  return shown;
}

const identity = (s: AppState) => s;

/**
 * A selector on the state as the DOM shows it (see above). Like the store's own hook, the
 * selector must return the same value for the same state (a field, or a memoised derivation
 * such as selectDerived).
 */
export function useLiveState(): AppState;
export function useLiveState<T>(selector: (s: AppState) => T): T;
export function useLiveState<T>(selector?: (s: AppState) => T): T | AppState {
  const select = selector ?? identity;
  return useSyncExternalStore(subscribe, () => select(shown));
}
