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
let overlaid: {
  readonly base: AppState;
  readonly values: PlayheadValues | null;
  readonly sweep: Sweep | null;
  state: AppState;
} | null = null;
const listeners = new Set<() => void>();
/** While held, time stands still for the playing angles: the figure is not on screen. */
let held = false;
const heldListeners = new Set<() => void>();

const isPlaying = (p: AppState['playing']) => p.phi || p.theta;

/**
 * A chapter's own number in [0, 1] that time moves there and back at a steady rate, as an
 * angle plays: the double cover's shrink of its loop. It lives here while it runs, laid over the
 * chapter's slice by `withPlayhead`, and goes into the store (through `commit`) when it stops.
 */
export interface SweepSpec {
  /** The slice (chapter id) and the key within it. */
  readonly slice: string;
  readonly key: string;
  /** The slice's defaults, for a state that holds none of its own yet. */
  readonly defaults: object;
  /** Where it starts, and its rate in units per second at speed 1 (the page's speed scales it). */
  readonly from: number;
  readonly rate: number;
  /** Writes the value it stopped at (the store, and so the link). */
  readonly commit: (value: number) => void;
}

interface Sweep {
  readonly spec: SweepSpec;
  readonly value: number;
  readonly direction: 1 | -1;
}

let sweep: Sweep | null = null;
const sweepListeners = new Set<() => void>();

function setSweep(next: Sweep | null): void {
  const changed = (sweep === null) !== (next === null);
  sweep = next;
  if (changed) for (const listener of sweepListeners) listener();
}

/** Starts a sweep (stopping, and committing, one that runs). It runs towards the far end first. */
export function startSweep(spec: SweepSpec): void {
  stopSweep();
  const from = Math.min(1, Math.max(0, Number.isFinite(spec.from) ? spec.from : 0));
  setSweep({ spec, value: from, direction: from >= 1 ? -1 : 1 });
}

/** Stops the sweep, if one runs, and commits where it is. */
export function stopSweep(): void {
  const running = sweep;
  if (!running) return;
  setSweep(null);
  running.spec.commit(running.value);
}

/** The slice and key that a sweep moves now, or null. */
export function sweeping(): string | null {
  return sweep ? `${sweep.spec.slice}.${sweep.spec.key}` : null;
}

/** Calls `listener` when a sweep starts or stops. Returns the unsubscribe function. */
export function subscribeSweep(listener: () => void): () => void {
  sweepListeners.add(listener);
  return () => {
    sweepListeners.delete(listener);
  };
}

/** The sweep's value after `step` units: there and back between 0 and 1. */
function sweptBy(current: Sweep, step: number): Sweep {
  let value = current.value + current.direction * step;
  let direction = current.direction;
  // A step is at most a fraction of the range (rate × MAX_FRAME_SECONDS), so one bounce will do.
  if (value >= 1) {
    value = Math.max(0, 2 - value);
    direction = -1;
  } else if (value <= 0) {
    value = Math.min(1, -value);
    direction = 1;
  }
  return { spec: current.spec, value, direction };
}

/**
 * Follows a write to the store: what plays and how fast, and, when the write set an angle or a
 * trace (the user acted, or the playhead was committed), the values to go on from.
 */
export function followStore(state: AppState, previous?: AppState): void {
  playing = state.playing;
  speed = state.speed;
  // A sweep's own value written to the store (a slider, a link) is the user's choice: it ends
  // the sweep, and what was written stands.
  if (sweep && previous && state.slices !== previous.slices) {
    const { slice, key } = sweep.spec;
    const now = (state.slices[slice] as Record<string, unknown> | undefined)?.[key];
    const before = (previous.slices[slice] as Record<string, unknown> | undefined)?.[key];
    if (now !== before) setSweep(null);
  }
  // Another chapter is another picture: nothing sweeps unseen. The value it stopped at is
  // committed after this write (a write from within a write's listeners would reorder them).
  if (
    sweep &&
    previous &&
    state.chapter !== previous.chapter &&
    state.chapter !== sweep.spec.slice
  ) {
    const left = sweep;
    setSweep(null);
    queueMicrotask(() => left.spec.commit(left.value));
  }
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
  if (held || !(dt > 0) || (!values && !sweep)) return;
  const seconds = Math.min(dt, MAX_FRAME_SECONDS);
  if (sweep) sweep = sweptBy(sweep, sweep.spec.rate * Math.abs(speed) * seconds);
  if (values) advanceAngles(values, speed * seconds);
  for (const listener of listeners) listener();
}

function advanceAngles(from: PlayheadValues, step: number): void {
  let { phi, theta, phiTrace, thetaTrace } = from;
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
}

/** The playing angles and traces as they are now; null at rest, when the store has them (a sweep aside). */
export function playheadValues(): PlayheadValues | null {
  return values;
}

/**
 * The state as it is at this moment: the store's `state` with the playhead's values over it
 * while an angle plays, and `state` itself at rest. The same object until either moves on.
 */
export function withPlayhead(state: AppState): AppState {
  if (!values && !sweep) return state;
  if (overlaid?.base !== state || overlaid.values !== values || overlaid.sweep !== sweep) {
    let next: AppState = values ? { ...state, ...values } : { ...state };
    if (sweep) {
      const { slice, key, defaults } = sweep.spec;
      const own = (state.slices[slice] as object | undefined) ?? defaults;
      next = { ...next, slices: { ...state.slices, [slice]: { ...own, [key]: sweep.value } } };
    }
    overlaid = { base: state, values, sweep, state: next };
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
