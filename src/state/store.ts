/**
 * The one store of the user's choices (zustand), and the actions that change it. It holds
 * choices only; every number shown is derived from them by `derive` in src/quaternion (see
 * derived.ts). What the choices are is said in ./choices.ts.
 */
import { create } from 'zustand';
import type { Lang } from '../i18n';
import { extendRange, startRange, type Vec3, wrapAngle } from '../quaternion';
import { type ChapterId, openingFrame, playableIn, startChapter } from './chapters';
import {
  type AngleId,
  type AppState,
  type Choices,
  defaultChoices,
  type FrameId,
  type PaletteId,
  type ThemeId,
  type ToggleId,
  type UrlIssue,
} from './choices';
import { DEFAULT_PHI, DEFAULT_THETA, MAX_SPEED, MIN_SPEED } from './defaults';
import { checkAxis } from './inputs';
import { followStore, playheadValues, withPlayhead } from './playhead';

export * from './choices';

export const useStore = create<AppState>()(() => ({
  ...defaultChoices('en'),
  phiTrace: startRange(DEFAULT_PHI),
  thetaTrace: startRange(DEFAULT_THETA),
  urlIssues: [],
  reframe: 0,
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

/**
 * The one check of lock (`lock=1`, a figure on a slide): every action that changes a parameter
 * writes through here, and while the figure is locked it writes nothing and returns false. The
 * camera and playback (play and pause, the playhead) do not pass here, nor does a whole state
 * read from a link (the page's own, Back and Forward, a lecture's step): lock keeps the
 * reader's actions off the parameters that the link fixed. `fromNow`: written over the
 * playhead's live angles (see setFromNow), for a change that moves an angle or a trace.
 */
function changeParams(patch: Partial<AppState>, fromNow = false): boolean {
  if (get().locked) return false;
  if (fromNow) setFromNow(patch);
  else set(patch);
  return true;
}

/** Fresh traces for the current angles. */
function freshTraces(s: Pick<Choices, 'phi' | 'theta'>) {
  return { phiTrace: startRange(s.phi), thetaTrace: startRange(s.theta) };
}

/**
 * Replaces all choices at once (from a link: the page's, Back and Forward, a lecture's step);
 * the traces start afresh. An angle the chapter cannot play does not play.
 */
export function applyChoices(choices: Choices, urlIssues: readonly UrlIssue[] = []): void {
  const playing = playableIn(choices.chapter, choices.playing);
  set({ ...choices, playing, ...freshTraces(choices), urlIssues, reframe: get().reframe + 1 });
}

/**
 * Applies some choices over the current ones (a preset, the worked example). It is a new
 * picture: the view is framed for it anew, as it is on a reset, and an orbit is let go.
 */
export function patchChoices(patch: Partial<Choices>): void {
  const next = { ...current(), ...patch };
  changeParams({ ...patch, ...freshTraces(next), ...reframed() }, true);
}

/** Lets an orbit go and asks for the view to be framed anew by the geometry. */
function reframed(): Pick<AppState, 'camera' | 'reframe'> {
  return { camera: null, reframe: get().reframe + 1 };
}

/** Sets φ (any finite angle; it wraps into (−π, π]); the θ trace depends on q and restarts. */
export function setPhi(phi: number): void {
  if (!Number.isFinite(phi)) return;
  const wrapped = wrapAngle(phi);
  const s = current();
  changeParams(
    { phi: wrapped, phiTrace: extendRange(s.phiTrace, wrapped), thetaTrace: startRange(s.theta) },
    true,
  );
}

/** Sets θ; the φ trace depends on p and restarts. */
export function setTheta(theta: number): void {
  if (!Number.isFinite(theta)) return;
  const wrapped = wrapAngle(theta);
  const s = current();
  changeParams(
    {
      theta: wrapped,
      thetaTrace: extendRange(s.thetaTrace, wrapped),
      phiTrace: startRange(s.phi),
    },
    true,
  );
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

/**
 * Sets an axis. A zero or non-finite vector is refused (returns false) and changes nothing, as
 * is any axis while the figure is locked.
 */
export function setAxis(which: 'n' | 'm', axis: Vec3): boolean {
  const checked = checkAxis(axis);
  if (!checked.ok) return false;
  return changeParams({ [which]: checked.value, ...freshTraces(current()) }, true);
}

/**
 * Plays or pauses an angle; what the playhead has reached is written in the same write. An
 * angle the chapter has no control for does not start.
 */
export function setPlaying(id: AngleId, on: boolean): void {
  const s = get();
  setFromNow({ playing: playableIn(s.chapter, { ...s.playing, [id]: on }) });
}

export function setSpeed(speed: number): void {
  if (!Number.isFinite(speed)) return;
  changeParams({ speed: Math.min(MAX_SPEED, Math.max(MIN_SPEED, speed)) });
}

export function setToggle(id: ToggleId, on: boolean): void {
  changeParams({ show: { ...get().show, [id]: on } });
}

export function setLang(lang: Lang): void {
  set({ lang });
}

/** Chooses the colours; like the language it is the reader's, so lock leaves it free. */
export function setPalette(palette: PaletteId): void {
  set({ palette });
}

/** Chooses the theme; like the palette it is the reader's, so lock leaves it free. */
export function setTheme(theme: ThemeId): void {
  set({ theme });
}

/**
 * Chooses how quaternions are read (the conventions panel; `order=`, `product=`, `sense=` in the
 * link). Like the language they are the reader's, so lock leaves them free.
 */
export function setConventions(patch: Partial<Pick<Choices, 'order' | 'product' | 'sense'>>): void {
  set(patch);
}

/**
 * Opens a chapter, in the frame it opens in. An angle that plays and that the chapter has no control for is paused where
 * it has got to (nothing may go on where nothing can stop it).
 */
export function setChapter(chapter: ChapterId): void {
  const playing = playableIn(chapter, get().playing);
  // Every chapter opens in its own frame (the world, or the q-frame of the 2+2 planes), and
  // another chapter is another picture: its view is framed for it, and an orbit is let go.
  const frame = openingFrame(chapter);
  if (playing === get().playing) set({ chapter, frame, welcome: false, ...reframed() });
  else setFromNow({ chapter, playing, frame, welcome: false, ...reframed() });
}

/**
 * Shows the welcome page before the chapters (from the first chapter's "Previous"). The
 * chapter becomes the first, where the welcome's Start leads; nothing there plays.
 */
export function showWelcome(): void {
  const chapter = startChapter();
  setFromNow({
    chapter,
    welcome: true,
    frame: openingFrame(chapter),
    playing: playableIn(chapter, get().playing),
    ...reframed(),
  });
}

/** Shows another frame; the view is framed anew for it, and an orbit is let go. */
export function setFrame(frame: FrameId): void {
  if (frame === get().frame) return;
  changeParams({ frame, ...reframed() });
}

/** "Reset view": the camera framed by the geometry (a lock leaves the camera free). */
export function requestFraming(): void {
  set(reframed());
}

/**
 * Remembers where the camera is, when a person has put it there (written to the link); null
 * for the view framed by the geometry.
 */
export function setCamera(camera: Vec3 | null): void {
  if (camera && ![camera.x, camera.y, camera.z].every(Number.isFinite)) return;
  set({ camera });
}

export function setSequence(sequence: readonly string[]): void {
  changeParams({ sequence });
}

/** Sets chapter `id`'s slice of the state (a slice's `patch`, ./slices.ts). */
export function setSlice(id: string, slice: object): void {
  changeParams({ slices: { ...get().slices, [id]: slice } });
}

export function clearTraces(): void {
  setFromNow(freshTraces(current()));
}

export function dismissUrlIssues(): void {
  set({ urlIssues: [] });
}

/**
 * Back to the default choices, keeping the language, the palette, the theme, the conventions,
 * the background, the scale and the chapter (or the welcome).
 */
export function resetChoices(): void {
  const { lang, palette, theme, transparent, scale, chapter, welcome } = get();
  const { order, product, sense } = get();
  const choices = {
    ...defaultChoices(lang, chapter),
    palette,
    theme,
    order,
    product,
    sense,
    transparent,
    scale,
    welcome,
  };
  changeParams({ ...choices, ...freshTraces(choices), urlIssues: [], ...reframed() });
}
