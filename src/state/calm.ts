/**
 * The state as the DOM sees it, which may lag the store while an angle plays. At rest both
 * copies below are the store itself, change for change (a slider drag updates every number and
 * every 2D figure at once). While an angle plays:
 * - `useCalm`, for readouts, sliders and words, follows at most every CALM_INTERVAL_MS: numbers
 *   that change 60 times a second cannot be read anyway;
 * - `useFigureState`, for the 2D figures (SVG), follows every FIGURE_EVERY-th change, i.e. at
 *   half the frame rate: smooth motion, at half the cost.
 * Re-rendering, laying out and repainting the panel on every frame cost the 3D scene up to two
 * thirds of its frame rate in software rendering (DESIGN.md, Budgets). The 3D scene never reads
 * these; it follows the store directly. When the angles stop, both catch up in the same update.
 */
import { create } from 'zustand';
import { type AppState, useStore } from './store';

/** While an angle plays, readouts are refreshed at most this often (10 times a second). */
export const CALM_INTERVAL_MS = 100;
/** While an angle plays, 2D figures take every second change (one a frame: 30 a second). */
export const FIGURE_EVERY = 2;

export const useCalm = create<AppState>()(() => useStore.getState());
export const useFigureState = create<AppState>()(() => useStore.getState());

const isPlaying = (s: AppState) => s.playing.phi || s.playing.theta;

let timer: ReturnType<typeof setTimeout> | undefined;
let skipped = 0;

function publishCalm() {
  clearTimeout(timer);
  timer = undefined;
  useCalm.setState(useStore.getState(), true);
}

useStore.subscribe((s) => {
  if (!isPlaying(s)) {
    skipped = 0;
    publishCalm();
    useFigureState.setState(s, true);
    return;
  }
  if (timer === undefined) timer = setTimeout(publishCalm, CALM_INTERVAL_MS);
  if (++skipped >= FIGURE_EVERY) {
    skipped = 0;
    useFigureState.setState(s, true);
  }
});
