/**
 * The state as the DOM sees it, which may lag the store while an angle plays. At rest both
 * hooks below are the store itself, change for change (a slider drag updates every number and
 * every 2D figure at once). While an angle plays:
 * - `useCalm`, for readouts, sliders and words, follows a snapshot taken at most every
 *   CALM_INTERVAL_MS: numbers that change 60 times a second cannot be read anyway;
 * - `useFigureState`, for the 2D figures (SVG), follows a snapshot taken at every
 *   FIGURE_EVERY-th change, i.e. at half the frame rate: smooth motion, at half the cost.
 * Re-rendering, laying out and repainting the panel on every frame cost the 3D scene up to two
 * thirds of its frame rate in software rendering (DESIGN.md, Budgets). The 3D scene never reads
 * these; it follows the store directly. When the angles stop, both catch up in the same update.
 *
 * Both are plain selectors on the one store, reading a snapshot while playing: no second store
 * whose updates React would have to schedule (10 000 synchronous input events once made such a
 * second store exceed React's nested-update limit). While an angle plays the store changes on
 * every frame, so a new snapshot is seen at most one frame after it was taken.
 */
import { type AppState, useStore } from './store';

/** While an angle plays, readouts are refreshed at most this often (10 times a second). */
export const CALM_INTERVAL_MS = 100;
/** While an angle plays, 2D figures take every second change (one a frame: 30 a second). */
export const FIGURE_EVERY = 2;

const isPlaying = (s: AppState) => s.playing.phi || s.playing.theta;

let calm: AppState = useStore.getState();
let figure: AppState = calm;
let lastCalm = Number.NEGATIVE_INFINITY;
let skipped = 0;

useStore.subscribe((s) => {
  if (!isPlaying(s)) {
    calm = s;
    figure = s;
    skipped = 0;
    lastCalm = Number.NEGATIVE_INFINITY;
    return;
  }
  const now = performance.now();
  if (now - lastCalm >= CALM_INTERVAL_MS) {
    calm = s;
    lastCalm = now;
  }
  if (++skipped >= FIGURE_EVERY) {
    skipped = 0;
    figure = s;
  }
});

const identity = (s: AppState) => s;

/** A selector on the store, reading the calm snapshot while an angle plays. */
export function useCalm(): AppState;
export function useCalm<T>(selector: (s: AppState) => T): T;
export function useCalm<T>(selector?: (s: AppState) => T): T | AppState {
  const select = selector ?? identity;
  return useStore((s) => select(isPlaying(s) ? calm : s));
}

/** A selector on the store, reading the 2D figures' snapshot while an angle plays. */
export function useFigureState(): AppState;
export function useFigureState<T>(selector: (s: AppState) => T): T;
export function useFigureState<T>(selector?: (s: AppState) => T): T | AppState {
  const select = selector ?? identity;
  return useStore((s) => select(isPlaying(s) ? figure : s));
}
