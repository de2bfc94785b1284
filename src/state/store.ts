/**
 * The one store of the user's choices (zustand). It holds choices only; every number shown
 * is derived from them by `derive` in src/quaternion (see derived.ts).
 */
import { create } from 'zustand';
import type { Lang, MessageKey } from '../i18n';
import { type AngleRange, extendRange, startRange, type Vec3, wrapAngle } from '../quaternion';
import { type ChapterId, startChapter } from './chapters';
import {
  DEFAULT_M,
  DEFAULT_N,
  DEFAULT_PHI,
  DEFAULT_SPEED,
  DEFAULT_THETA,
  MAX_SPEED,
  MIN_SPEED,
} from './defaults';
import { checkAxis } from './inputs';
import { followStore, playheadValues, withPlayhead } from './playhead';

export type { ChapterId } from './chapters';

/** Objects a person can show or hide. Each chapter offers the ones it draws. */
export const TOGGLE_IDS = [
  'cylinder',
  'cylinderM',
  'trace',
  'path',
  'sphere',
  'arcs',
  'cone',
  'compare',
  'axes',
  'labels',
] as const;
export type ToggleId = (typeof TOGGLE_IDS)[number];
export type Toggles = { readonly [K in ToggleId]: boolean };

/** The angles that can play. */
export const ANGLE_IDS = ['phi', 'theta'] as const;
export type AngleId = (typeof ANGLE_IDS)[number];

/** Which frame the 3D scene and the tables are shown in (DESIGN.md geometry 5). */
export const FRAME_IDS = ['world', 'q', 'p'] as const;
export type FrameId = (typeof FRAME_IDS)[number];

/** A parameter of the link that could not be used, and why. */
export interface UrlIssue {
  readonly param: string;
  /** Why it was ignored, as a message key (both languages say it). */
  readonly reason: MessageKey;
  readonly vars?: Readonly<Record<string, string>>;
}

export interface Choices {
  readonly chapter: ChapterId;
  readonly lang: Lang;
  /** q = cos φ + n sin φ; n is kept as a unit vector. */
  readonly n: Vec3;
  readonly phi: number;
  /** p = cos θ + m sin θ; m is kept as a unit vector. */
  readonly m: Vec3;
  readonly theta: number;
  /** Which angles are playing. */
  readonly playing: { readonly [A in AngleId]: boolean };
  /** Playback speed, radians per second. */
  readonly speed: number;
  readonly show: Toggles;
  /** The frame the scene is shown in. */
  readonly frame: FrameId;
  /** The camera position (it always looks at the origin); null for the starting view. */
  readonly camera: Vec3 | null;
  /** Embedded in another page: the figure and, if `embedControls`, its controls only. */
  readonly embed: boolean;
  readonly embedControls: boolean;
  /** The parameters cannot be changed (for a figure on a slide). */
  readonly locked: boolean;
  /** A lecture sequence: states as query strings, stepped through in presenter mode. */
  readonly sequence: readonly string[];
  /** Each chapter's own choices, by chapter id (./slices.ts); a missing slice has its defaults. */
  readonly slices: Readonly<Record<string, object>>;
}

export interface AppState extends Choices {
  /** The values φ has taken since its trace was last cleared (its trace depends on n, m, θ). */
  readonly phiTrace: AngleRange;
  /** The values θ has taken since its trace was last cleared (its trace depends on n, φ, m). */
  readonly thetaTrace: AngleRange;
  /** What the link asked for that could not be used. */
  readonly urlIssues: readonly UrlIssue[];
}

export const DEFAULT_TOGGLES: Toggles = {
  cylinder: true,
  cylinderM: true,
  trace: true,
  path: true,
  sphere: true,
  arcs: true,
  cone: true,
  compare: false,
  axes: true,
  labels: true,
};

export function defaultChoices(lang: Lang): Choices {
  return {
    chapter: startChapter(),
    lang,
    n: DEFAULT_N,
    phi: DEFAULT_PHI,
    m: DEFAULT_M,
    theta: DEFAULT_THETA,
    playing: { phi: false, theta: false },
    speed: DEFAULT_SPEED,
    show: DEFAULT_TOGGLES,
    frame: 'world',
    camera: null,
    embed: false,
    embedControls: true,
    locked: false,
    sequence: [],
    slices: {},
  };
}

/** The names of the choices: what the URL carries. */
const CHOICE_KEYS = Object.keys(defaultChoices('en')) as (keyof Choices)[];

/** The choices alone, without traces or notices: what the URL carries. */
export function choicesOf(s: Choices): Choices {
  return Object.fromEntries(CHOICE_KEYS.map((key) => [key, s[key]])) as unknown as Choices;
}

export const useStore = create<AppState>()(() => ({
  ...defaultChoices('en'),
  phiTrace: startRange(DEFAULT_PHI),
  thetaTrace: startRange(DEFAULT_THETA),
  urlIssues: [],
}));

// The playhead (playhead.ts) follows every write. Subscribed first, so whatever else hears of a
// write finds the playhead in step with it.
followStore(useStore.getState());
useStore.subscribe(followStore);

const set = useStore.setState;
const get = useStore.getState;
/** The state as it is now: while an angle plays, its live value and trace over the store's. */
const current = () => withPlayhead(get());

/**
 * Writes `patch` over the playhead's live angles and traces, in one write: an action taken
 * while an angle plays goes on from where the angle is, and the store holds that value.
 */
function setFromNow(patch: Partial<AppState>): void {
  set({ ...playheadValues(), ...patch });
}

/** Writes the playing angles and their traces as they are now into the store (at rest, nothing). */
export function commitPlayhead(): void {
  if (playheadValues()) setFromNow({});
}

/** Fresh traces for the current angles. */
function freshTraces(s: Pick<Choices, 'phi' | 'theta'>) {
  return { phiTrace: startRange(s.phi), thetaTrace: startRange(s.theta) };
}

/** Replaces all choices at once (from a link, a preset or a reset); the traces start afresh. */
export function applyChoices(choices: Choices, urlIssues: readonly UrlIssue[] = []): void {
  set({ ...choices, ...freshTraces(choices), urlIssues });
}

/** Applies some choices over the current ones (a preset, the worked example). */
export function patchChoices(patch: Partial<Choices>): void {
  const next = { ...current(), ...patch };
  setFromNow({ ...patch, ...freshTraces(next) });
}

/** Sets φ (any finite angle; it wraps into (−π, π]); the θ trace depends on q and restarts. */
export function setPhi(phi: number): void {
  if (!Number.isFinite(phi)) return;
  const wrapped = wrapAngle(phi);
  const s = current();
  setFromNow({
    phi: wrapped,
    phiTrace: extendRange(s.phiTrace, wrapped),
    thetaTrace: startRange(s.theta),
  });
}

/** Sets θ; the φ trace depends on p and restarts. */
export function setTheta(theta: number): void {
  if (!Number.isFinite(theta)) return;
  const wrapped = wrapAngle(theta);
  const s = current();
  setFromNow({
    theta: wrapped,
    thetaTrace: extendRange(s.thetaTrace, wrapped),
    phiTrace: startRange(s.phi),
  });
}

/** Sets an angle by its id. */
export function setAngle(id: AngleId, value: number): void {
  if (id === 'phi') setPhi(value);
  else setTheta(value);
}

/** Turns an angle by `by` radians from where it is now (while it plays, from its live value). */
export function stepAngle(id: AngleId, by: number): void {
  setAngle(id, current()[id] + by);
}

/** Sets an axis. A zero or non-finite vector is refused (returns false) and changes nothing. */
export function setAxis(which: 'n' | 'm', axis: Vec3): boolean {
  const checked = checkAxis(axis);
  if (!checked.ok) return false;
  setFromNow({ [which]: checked.value, ...freshTraces(current()) });
  return true;
}

/** Plays or pauses an angle; what the playhead has reached is written in the same write. */
export function setPlaying(id: AngleId, on: boolean): void {
  setFromNow({ playing: { ...get().playing, [id]: on } });
}

export function setSpeed(speed: number): void {
  if (!Number.isFinite(speed)) return;
  set({ speed: Math.min(MAX_SPEED, Math.max(MIN_SPEED, speed)) });
}

export function setToggle(id: ToggleId, on: boolean): void {
  set({ show: { ...get().show, [id]: on } });
}

export function setLang(lang: Lang): void {
  set({ lang });
}

export function setChapter(chapter: ChapterId): void {
  set({ chapter });
}

export function setFrame(frame: FrameId): void {
  set({ frame });
}

/** Remembers where the camera is (written to the link); null for the starting view. */
export function setCamera(camera: Vec3 | null): void {
  if (camera && ![camera.x, camera.y, camera.z].every(Number.isFinite)) return;
  set({ camera });
}

export function setSequence(sequence: readonly string[]): void {
  set({ sequence });
}

export function clearTraces(): void {
  setFromNow(freshTraces(current()));
}

export function dismissUrlIssues(): void {
  set({ urlIssues: [] });
}

/** Back to the default choices, keeping the language and the chapter. */
export function resetChoices(): void {
  const { lang, chapter } = get();
  applyChoices({ ...defaultChoices(lang), chapter });
}
