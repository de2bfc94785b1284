/**
 * What the special-frames chapter shows, as pure functions of the derived geometry and the
 * store, and the one rule tying the frame switch to the steps:
 *
 * - `frame` says where the three turns lead (the q-frame or the p-frame); `frameStep` says how
 *   many of them are made. No turn made is the world, so frame = 'world' exactly when
 *   frameStep = 0, and the switch's pressed button always names what is shown.
 * - From the world, stepping forward takes the article's path, to the q-frame.
 */
import {
  type Derived,
  FRAME_STEP_COUNT,
  inFrame,
  length,
  partialFrameRotation,
  type Quat,
  type SpecialForm,
  type SpecialFrame,
  specialFormOfProduct,
  vec3,
} from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { type AppState, type FrameId, setFrame, useStore } from '../../state/store';
import { framesState, setFrameStep } from './state';

/** Below this, a table entry counts as zero: it is zero up to rounding (and to 4 decimals). */
export const ZERO_TOLERANCE = 5e-5;

/** Below this length a vector part counts as zero: the quaternion is ±1. */
const NO_VECTOR = 1e-9;

/** The frame the turns lead to. */
export type FrameTarget = 'q' | 'p';

/** What the turns shown depend on: the frame they lead to, and how many are made (0–3). */
export interface FrameTurns {
  readonly frame: FrameId;
  readonly frameStep: number;
}

/** The turns of a state: its frame, and this chapter's step. */
export function turnsOf(s: Pick<AppState, 'frame' | 'slices'>): FrameTurns {
  return { frame: s.frame, frameStep: framesState.of(s).step };
}

/** The frame the turns lead to: the p-frame when chosen, else the article's q-frame. */
export function targetOf(frame: FrameId): FrameTarget {
  return frame === 'p' ? 'p' : 'q';
}

/** The special frame the turns lead to. */
export function targetFrame(d: Derived, frame: FrameId): SpecialFrame {
  return targetOf(frame) === 'p' ? d.pFrame : d.qFrame;
}

/** The rotation of the scene: the first `frameStep` turns towards the target frame. */
export function framesRotation(d: Derived, s: FrameTurns): Quat {
  return partialFrameRotation(targetFrame(d, s.frame), s.frameStep);
}

/** One row of the component table: a quaternion seen in the current partial frame. */
export interface ComponentRow {
  readonly id: 'q' | 'p' | 'qp';
  readonly value: Quat;
}

/** q, p and qp in the current partial frame (R a R⁻¹ for each). */
export function componentRows(d: Derived, s: FrameTurns): readonly ComponentRow[] {
  const { q, p, qp } = inFrame(d, framesRotation(d, s));
  return [
    { id: 'q', value: q },
    { id: 'p', value: p },
    { id: 'qp', value: qp },
  ];
}

/** q in its special frame, and the pieces of (6.16)–(6.18) worked out from p there. */
export interface QFrameForms {
  /** q in the q-frame: e^{kφ}, only w and z non-zero. */
  readonly q: Quat;
  readonly form: SpecialForm;
}

/**
 * The simple forms (6.16)–(6.18) of the current q and p in the q-frame, for quaternion angle
 * `phi` (the φ that `d` was derived from). The q-frame is built from the axes, so its own .p is
 * the turned axis m; p itself is turned here.
 */
export function qFrameForms(d: Derived, phi: number): QFrameForms {
  const { q, p } = inFrame(d, d.qFrame.rotation);
  return { q, form: specialFormOfProduct(phi, p) };
}

/** True for a table entry shown as zero. */
export function isZero(component: number): boolean {
  return Math.abs(component) < ZERO_TOLERANCE;
}

/** The state of one of the three turns in the list. */
export type TurnState = 'made' | 'next' | 'later';

export function turnState(index: number, frameStep: number): TurnState {
  if (index < frameStep) return 'made';
  return index === frameStep ? 'next' : 'later';
}

/** The coordinate axis to highlight: the latest turn made, or the first one before any. */
export function highlightedTurn(frameStep: number): { index: number; made: boolean } {
  return { index: Math.max(frameStep - 1, 0), made: frameStep > 0 };
}

/** The colour of the axis being turned about: no quaternion's colour, so it reads as "the frame". */
export const TURN_COLOR = PALETTE.turn;

/** The axes of the three turns, in order (specialFrame's steps are always y, x, z). */
export const TURN_AXES = ['y', 'x', 'z'] as const;

export const TURN_AXIS_VECTORS = {
  y: vec3(0, 1, 0),
  x: vec3(1, 0, 0),
  z: vec3(0, 0, 1),
} as const;

/** The degenerate cases of the current frame, named from the target's point of view. */
export interface FramesNotes {
  /** The quaternion put on the z-axis ('q' in the q-frame) and the other one. */
  readonly first: FrameTarget;
  readonly second: FrameTarget;
  /** The first has vec = 0 (it is ±1): its chosen axis is used instead. */
  readonly firstIsOne: boolean;
  /** The second has vec = 0: the third turn uses its chosen axis. */
  readonly secondIsOne: boolean;
  /** The second's axis is along the first's: the third turn is free, made the identity. */
  readonly thirdFree: boolean;
}

export function framesNotes(d: Derived, frame: FrameId): FramesNotes {
  const first = targetOf(frame);
  const second: FrameTarget = first === 'q' ? 'p' : 'q';
  const vectorLength = (a: Quat) => length(vec3(a.x, a.y, a.z));
  const [a, b] = first === 'q' ? [d.q, d.p] : [d.p, d.q];
  return {
    first,
    second,
    firstIsOne: vectorLength(a) < NO_VECTOR,
    secondIsOne: vectorLength(b) < NO_VECTOR,
    thirdFree: targetFrame(d, frame).pOnAxis,
  };
}

/** Makes the first `step` turns (0–3), keeping frame = 'world' exactly at step 0. */
export function goToStep(step: number): void {
  const k = Math.min(FRAME_STEP_COUNT, Math.max(0, Math.round(step)));
  const { frame } = useStore.getState();
  if (k === 0) setFrame('world');
  else if (frame === 'world') setFrame('q');
  setFrameStep(k);
}

/** The frame switch of this chapter: the world is no turn; a special frame is all three. */
export function goToFrame(frame: FrameId): void {
  setFrame(frame);
  setFrameStep(frame === 'world' ? 0 : FRAME_STEP_COUNT);
}

/**
 * Brings a state from a link or another chapter under this chapter's rule: a step without a
 * frame leads to the q-frame; a special frame without a step is shown whole.
 */
export function normaliseFrameState(): void {
  const { frame, frameStep } = turnsOf(useStore.getState());
  if (frame === 'world' && frameStep > 0) setFrame('q');
  else if (frame !== 'world' && frameStep === 0) setFrameStep(FRAME_STEP_COUNT);
}
