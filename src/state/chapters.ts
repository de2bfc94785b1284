/**
 * The chapters as the state layer knows them, installed by the chapters' registry: their ids and
 * their slices of the state (./slices.ts). The state layer knows no chapter by name.
 * `ChapterId` is the union of the registered ids (the registry adds them to `KnownChapters` by
 * declaration merging).
 */
import type { AngleId, FrameId } from './choices';
import type { AnySlice } from './slices';

// biome-ignore lint/suspicious/noEmptyInterface: filled by declaration merging
export interface KnownChapters {}
export type ChapterId = keyof KnownChapters & string;

let ids: readonly ChapterId[] = [];
let start: ChapterId | undefined;
let slices: readonly AnySlice[] = [];
let playable: Readonly<Record<string, readonly AngleId[]>> = {};
let frameChoices: Readonly<Record<string, ChapterFrames>> = {};
const EVERY_ANGLE: readonly AngleId[] = ['phi', 'theta'];
/**
 * The frames a chapter's scene can be shown in (DESIGN.md, Views: one meaning of "frame"), and
 * the one it opens in. A chapter without it has no frame choice and is shown in the world.
 */
export interface ChapterFrames {
  readonly offered: readonly FrameId[];
  readonly opensIn: FrameId;
}

/** Which angles play (as in the store's `playing`). */
type Playing = { readonly [A in AngleId]: boolean };

/**
 * Called by the registry before the link is read: the ids in reading order, where a bare link
 * opens, the chapters' slices, the angles of the chapters that cannot play every angle, and the
 * frames of the chapters that offer a frame choice.
 */
export function installChapters(
  list: readonly ChapterId[],
  startAt: ChapterId,
  chapterSlices: readonly AnySlice[],
  chapterPlays: Readonly<Record<string, readonly AngleId[]>> = {},
  chapterFrames: Readonly<Record<string, ChapterFrames>> = {},
): void {
  ids = list;
  start = startAt;
  slices = chapterSlices;
  playable = chapterPlays;
  frameChoices = chapterFrames;
}

/** The frames chapter `id` offers, in the order its switch shows them; none without a choice. */
export function offeredFrames(id: string): readonly FrameId[] {
  return Object.hasOwn(frameChoices, id) ? (frameChoices[id]?.offered ?? []) : [];
}

/** The frame chapter `id` opens in: the one it declares, else the world. */
export function openingFrame(id: string): FrameId {
  return Object.hasOwn(frameChoices, id) ? (frameChoices[id]?.opensIn ?? 'world') : 'world';
}

/** The angles chapter `id` has a play and pause control for: every angle, unless it says less. */
export function playableAngles(id: ChapterId): readonly AngleId[] {
  return Object.hasOwn(playable, id) ? (playable[id] ?? EVERY_ANGLE) : EVERY_ANGLE;
}

/**
 * `playing` without the angles that chapter `id` has no control for: what plays can always be
 * paused where it is seen. The same object when nothing is taken out.
 */
export function playableIn(id: ChapterId, playing: Playing): Playing {
  const can = playableAngles(id);
  const phi = playing.phi && can.includes('phi');
  const theta = playing.theta && can.includes('theta');
  return phi === playing.phi && theta === playing.theta ? playing : { phi, theta };
}

/** The installed chapters' slices of the state. */
export function installedSlices(): readonly AnySlice[] {
  return slices;
}

/** The chapter ids in reading order. */
export function chapterIds(): readonly ChapterId[] {
  return ids;
}

/** True for a registered chapter id. */
export function isChapterId(value: string): value is ChapterId {
  return (ids as readonly string[]).includes(value);
}

/**
 * The chapter a link without `ch=` opens. Before the registry has installed the chapters (while
 * the store module itself starts) there is none yet: the empty id, replaced when the link is read.
 */
export function startChapter(): ChapterId {
  return start ?? ('' as ChapterId);
}
