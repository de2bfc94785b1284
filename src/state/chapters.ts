/**
 * The chapters as the state layer knows them, installed by the chapters' registry: their ids and
 * their slices of the state (./slices.ts). The state layer knows no chapter by name.
 * `ChapterId` is the union of the registered ids (the registry adds them to `KnownChapters` by
 * declaration merging).
 */
import type { AnySlice } from './slices';

// biome-ignore lint/suspicious/noEmptyInterface: filled by declaration merging
export interface KnownChapters {}
export type ChapterId = keyof KnownChapters & string;

let ids: readonly ChapterId[] = [];
let start: ChapterId | undefined;
let slices: readonly AnySlice[] = [];

/**
 * Called by the registry before the link is read: the ids in reading order, where a bare link
 * opens, and the chapters' slices.
 */
export function installChapters(
  list: readonly ChapterId[],
  startAt: ChapterId,
  chapterSlices: readonly AnySlice[],
): void {
  ids = list;
  start = startAt;
  slices = chapterSlices;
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
