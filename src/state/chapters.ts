/**
 * The chapter ids, as the chapters' registry installs them: the state layer knows no chapter
 * by name. `ChapterId` is the union of the registered ids (the registry adds them to
 * `KnownChapters` by declaration merging).
 */

// biome-ignore lint/suspicious/noEmptyInterface: filled by declaration merging
export interface KnownChapters {}
export type ChapterId = keyof KnownChapters & string;

let ids: readonly ChapterId[] = [];
let start: ChapterId | undefined;

/** Called once by the registry, before the link is read: the ids in reading order, and where a bare link opens. */
export function installChapterIds(list: readonly ChapterId[], startAt: ChapterId): void {
  ids = list;
  start = startAt;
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
