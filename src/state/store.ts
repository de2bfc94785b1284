/**
 * The one store of the user's choices (zustand). It holds choices only; every number shown
 * is derived from them by `derive` in src/quaternion (see derived.ts).
 */
import { create } from 'zustand';
import type { Lang, MessageKey } from '../i18n';
import {
  type AngleRange,
  BASIS_UNITS,
  type BasisUnit,
  type Complex,
  extendRange,
  startRange,
  type Vec3,
  wrapAngle,
} from '../quaternion';
import { type ChapterId, startChapter } from './chapters';
import {
  DEFAULT_M,
  DEFAULT_N,
  DEFAULT_PHI,
  DEFAULT_SPEED,
  DEFAULT_THETA,
  DEFAULT_Z1,
  DEFAULT_Z2,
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

/** Algebra chapter: which 3D picture is shown. */
export const ALGEBRA_VIEWS = ['product', 'basis'] as const;
export type AlgebraView = (typeof ALGEBRA_VIEWS)[number];
/** Algebra chapter: the range and step of the inverse block's length s. */
export const INVERSE_SCALE = { min: 0.25, max: 2, step: 0.05 } as const;

/** The algebra chapter's choices. */
export interface AlgebraChoices {
  readonly view: AlgebraView;
  /** The picked cell of the unit table: row times column. */
  readonly row: BasisUnit;
  readonly column: BasisUnit;
  /** How far the basis has turned: 0 shows i, j, k; 1 the article's i′, j′, k′. */
  readonly turn: number;
  /** a = s·q in the inverse block, so that |a| ≠ 1 can be seen. */
  readonly scale: number;
}

/** Complex chapter: half-widths of the view, in units of the plane; 3 × 3 = 9 must fit. */
export const COMPLEX_EXTENTS = [1.5, 2.5, 4, 6, 10] as const;

/** The complex chapter's choices about what is drawn. */
export interface ComplexViewChoices {
  /** Index into COMPLEX_EXTENTS. */
  readonly zoom: number;
  readonly conjugates: boolean;
  readonly euler: boolean;
}

/** Worked example: the article's printed φ = 70°, or the meant φ = 35°. */
export const EXAMPLE_ANGLES = ['article', 'meant'] as const;
export type ExampleAngle = (typeof EXAMPLE_ANGLES)[number];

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
  /** Special-frames chapter: how many of the three turns are made (0–3). */
  readonly frameStep: number;
  /** Rotation chapter: 0 shows q p q⁻¹ at once; 1 and 2 show the two steps p → pq⁻¹ → q(pq⁻¹). */
  readonly conjStep: number;
  /** Unit-quaternion chapter: show −q beside q. */
  readonly negate: boolean;
  /** Complex-numbers chapter: the two factors. */
  readonly z1: Complex;
  readonly z2: Complex;
  readonly complexView: ComplexViewChoices;
  readonly algebra: AlgebraChoices;
  readonly example: ExampleAngle;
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

export const DEFAULT_ALGEBRA: AlgebraChoices = {
  view: 'product',
  row: 'i',
  column: 'j',
  turn: 1,
  scale: 1.5,
};

export const DEFAULT_COMPLEX_VIEW: ComplexViewChoices = {
  zoom: 1,
  conjugates: true,
  euler: false,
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
    frameStep: 0,
    conjStep: 0,
    negate: false,
    z1: DEFAULT_Z1,
    z2: DEFAULT_Z2,
    complexView: DEFAULT_COMPLEX_VIEW,
    algebra: DEFAULT_ALGEBRA,
    example: 'article',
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

/** Special-frames chapter: 0 (world) to 3 (all three turns made). */
export function setFrameStep(step: number): void {
  if (!Number.isInteger(step)) return;
  set({ frameStep: Math.min(3, Math.max(0, step)) });
}

/** Rotation chapter: 0 (direct), 1 (p q⁻¹), 2 (q(p q⁻¹)). */
export function setConjStep(step: number): void {
  if (!Number.isInteger(step)) return;
  set({ conjStep: Math.min(2, Math.max(0, step)) });
}

export function setNegate(negate: boolean): void {
  set({ negate });
}

/** Complex chapter: sets a factor; non-finite parts are refused. */
export function setComplex(which: 'z1' | 'z2', z: Complex): void {
  if (!Number.isFinite(z.re) || !Number.isFinite(z.im)) return;
  set({ [which]: z });
}

/**
 * Algebra chapter: changes some of its choices. Values out of range are clamped, a non-finite
 * number or an unknown unit changes nothing.
 */
export function setAlgebra(patch: Partial<AlgebraChoices>): void {
  const a = get().algebra;
  const next = { ...a };
  if (patch.view !== undefined && (ALGEBRA_VIEWS as readonly string[]).includes(patch.view))
    next.view = patch.view;
  if (patch.row !== undefined && BASIS_UNITS.includes(patch.row)) next.row = patch.row;
  if (patch.column !== undefined && BASIS_UNITS.includes(patch.column)) next.column = patch.column;
  if (patch.turn !== undefined && Number.isFinite(patch.turn))
    next.turn = Math.min(1, Math.max(0, patch.turn));
  if (patch.scale !== undefined && Number.isFinite(patch.scale))
    next.scale = Math.min(INVERSE_SCALE.max, Math.max(INVERSE_SCALE.min, patch.scale));
  set({ algebra: next });
}

/** Complex chapter: the zoom (an index into COMPLEX_EXTENTS, clamped) and the helpers drawn. */
export function setComplexView(patch: Partial<ComplexViewChoices>): void {
  const v = get().complexView;
  const zoom =
    patch.zoom !== undefined && Number.isInteger(patch.zoom)
      ? Math.min(COMPLEX_EXTENTS.length - 1, Math.max(0, patch.zoom))
      : v.zoom;
  set({
    complexView: {
      zoom,
      conjugates: patch.conjugates ?? v.conjugates,
      euler: patch.euler ?? v.euler,
    },
  });
}

export function setExampleAngle(example: ExampleAngle): void {
  if ((EXAMPLE_ANGLES as readonly string[]).includes(example)) set({ example });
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
