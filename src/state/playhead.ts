/**
 * The playhead: where the playing angles are now. Time is not state (DESIGN.md, Architecture):
 * while an angle plays, its value and its trace advance here, in plain module state, once per
 * drawn frame (the canvas's render loop calls `advancePlayhead`), and subscribers hear of it
 * synchronously, so the scene is updated in place in the frame that is drawn next. The store
 * holds what the user chose. It is written when the user acts and when playback pauses or
 * stops; then the playhead's values go into the store in the same write (store.ts).
 *
 * The store keeps the playhead in step (store.ts calls `followStore` on every write): a write
 * that sets an angle or a trace is what the user chose, and the playhead goes on from there.
 */
import { extendRange, startRange, wrapAngle } from '../quaternion';
import type { AppState } from './choices';

/** The part of the state that time moves while an angle plays. */
export type PlayheadValues = Pick<AppState, 'phi' | 'theta' | 'phiTrace' | 'thetaTrace'>;

/**
 * The longest step of time one frame may take, seconds. A long pause between frames (a
 * background tab, a slow first frame) must not make the angle jump by a large step.
 */
export const MAX_FRAME_SECONDS = 0.1;

let playing: AppState['playing'] = { phi: false, theta: false };
let speed = 0;
let values: PlayheadValues | null = null;
/** The state `withPlayhead` made last, kept until the store or the playhead moves on. */
let overlaid: { readonly base: AppState; readonly values: PlayheadValues; state: AppState } | null =
  null;
const listeners = new Set<() => void>();
/** While held, time stands still for the playing angles: the figure is not on screen. */
let held = false;
const heldListeners = new Set<() => void>();

const isPlaying = (p: AppState['playing']) => p.phi || p.theta;

/**
 * Follows a write to the store: what plays and how fast, and, when the write set an angle or a
 * trace (the user acted, or the playhead was committed), the values to go on from.
 */
export function followStore(state: AppState, previous?: AppState): void {
  playing = state.playing;
  speed = state.speed;
  if (!isPlaying(playing)) {
    values = null;
    return;
  }
  const moved =
    !values ||
    !previous ||
    state.phi !== previous.phi ||
    state.theta !== previous.theta ||
    state.phiTrace !== previous.phiTrace ||
    state.thetaTrace !== previous.thetaTrace;
  if (moved) {
    const { phi, theta, phiTrace, thetaTrace } = state;
    values = { phi, theta, phiTrace, thetaTrace };
  }
}

/**
 * Advances the playing angles by speed × dt (dt in seconds, at most MAX_FRAME_SECONDS; a
 * non-positive or NaN dt is no step) and tells the subscribers. Angles wrap into (−π, π]. One
 * playing angle extends its trace and restarts the other's, which depends on it; two playing
 * angles restart both, as each trace is the curve of one angle with the other fixed.
 * Nothing happens at rest.
 */
export function advancePlayhead(dt: number): void {
  if (!values || held || !(dt > 0)) return;
  const step = speed * Math.min(dt, MAX_FRAME_SECONDS);
  let { phi, theta, phiTrace, thetaTrace } = values;
  if (playing.phi) phi = wrapAngle(phi + step);
  if (playing.theta) theta = wrapAngle(theta + step);
  if (playing.phi && playing.theta) {
    phiTrace = startRange(phi);
    thetaTrace = startRange(theta);
  } else if (playing.phi) {
    phiTrace = extendRange(phiTrace, phi);
    thetaTrace = startRange(theta);
  } else {
    thetaTrace = extendRange(thetaTrace, theta);
    phiTrace = startRange(phi);
  }
  values = { phi, theta, phiTrace, thetaTrace };
  for (const listener of listeners) listener();
}

/** The playing angles and traces as they are now; null at rest, when the store has them. */
export function playheadValues(): PlayheadValues | null {
  return values;
}

/**
 * The state as it is at this moment: the store's `state` with the playhead's values over it
 * while an angle plays, and `state` itself at rest. The same object until either moves on.
 */
export function withPlayhead(state: AppState): AppState {
  if (!values) return state;
  if (overlaid?.base !== state || overlaid.values !== values) {
    overlaid = { base: state, values, state: { ...state, ...values } };
  }
  return overlaid.state;
}

/** Calls `listener` after each step of the playhead. Returns the unsubscribe function. */
export function subscribePlayhead(listener: () => void): () => void {
  listeners.add(listener);
  return () => {
    listeners.delete(listener);
  };
}

/**
 * Holds time while the figure cannot be seen (an embed on a slide the deck has preloaded but
 * not shown): the playing angles stay where they are, still playing, and go on once released.
 * The canvas then draws on demand only.
 */
export function setPlayheadHeld(next: boolean): void {
  if (held === next) return;
  held = next;
  for (const listener of heldListeners) listener();
}

/** Whether time is held (see setPlayheadHeld). */
export function playheadHeld(): boolean {
  return held;
}

/** Calls `listener` when time is held or released. Returns the unsubscribe function. */
export function subscribePlayheadHeld(listener: () => void): () => void {
  heldListeners.add(listener);
  return () => {
    heldListeners.delete(listener);
  };
}
