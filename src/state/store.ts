/**
 * The one store of the user's choices (zustand). It holds choices only; every number shown
 * is derived from them by `derive` in src/quaternion (see derived.ts).
 */
import { create } from 'zustand';
import type { Lang } from '../i18n';
import { type AngleRange, extendRange, startRange, type Vec3, wrapAngle } from '../quaternion';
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

export const CHAPTER_IDS = ['left'] as const;
export type ChapterId = (typeof CHAPTER_IDS)[number];

/** Objects a person can show or hide. */
export const TOGGLE_IDS = ['cylinder', 'trace', 'path', 'axes', 'labels'] as const;
export type ToggleId = (typeof TOGGLE_IDS)[number];
export type Toggles = { readonly [K in ToggleId]: boolean };

/** A parameter of the link that could not be used, and why. */
export interface UrlIssue {
  readonly param: string;
  readonly reason: string;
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
  readonly playing: boolean;
  /** Playback speed of φ, radians per second. */
  readonly speed: number;
  readonly show: Toggles;
}

export interface AppState extends Choices {
  /** The angles φ has visited since the trace was last cleared (the trace of qp). */
  readonly leftTrace: AngleRange;
  /** What the link asked for that could not be used. */
  readonly urlIssues: readonly UrlIssue[];
}

export const DEFAULT_TOGGLES: Toggles = {
  cylinder: true,
  trace: true,
  path: true,
  axes: true,
  labels: true,
};

export function defaultChoices(lang: Lang): Choices {
  return {
    chapter: 'left',
    lang,
    n: DEFAULT_N,
    phi: DEFAULT_PHI,
    m: DEFAULT_M,
    theta: DEFAULT_THETA,
    playing: false,
    speed: DEFAULT_SPEED,
    show: DEFAULT_TOGGLES,
  };
}

export const useStore = create<AppState>()(() => ({
  ...defaultChoices('en'),
  leftTrace: startRange(DEFAULT_PHI),
  urlIssues: [],
}));

const set = useStore.setState;
const get = useStore.getState;

/** Replaces all choices at once (from a link or a reset); the trace starts afresh. */
export function applyChoices(choices: Choices, urlIssues: readonly UrlIssue[] = []): void {
  set({ ...choices, leftTrace: startRange(choices.phi), urlIssues });
}

/** Sets φ (any finite angle; it wraps into (−π, π]) and extends the trace. */
export function setPhi(phi: number): void {
  if (!Number.isFinite(phi)) return;
  const wrapped = wrapAngle(phi);
  set({ phi: wrapped, leftTrace: extendRange(get().leftTrace, wrapped) });
}

/** Sets θ; the ellipse changes with p, so the trace starts afresh. */
export function setTheta(theta: number): void {
  if (!Number.isFinite(theta)) return;
  set({ theta: wrapAngle(theta), leftTrace: startRange(get().phi) });
}

/** Sets an axis. A zero or non-finite vector is refused (returns false) and changes nothing. */
export function setAxis(which: 'n' | 'm', axis: Vec3): boolean {
  const checked = checkAxis(axis);
  if (!checked.ok) return false;
  set({ [which]: checked.value, leftTrace: startRange(get().phi) });
  return true;
}

export function setPlaying(playing: boolean): void {
  set({ playing });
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

export function clearTrace(): void {
  set({ leftTrace: startRange(get().phi) });
}

export function dismissUrlIssues(): void {
  set({ urlIssues: [] });
}

/** Back to the default choices, keeping the language and the chapter. */
export function resetChoices(): void {
  const { lang, chapter } = get();
  applyChoices({ ...defaultChoices(lang), chapter });
}
