import type { ChapterId } from '../state/store';
import { leftChapter } from './left';
import type { Chapter } from './types';

/** The chapters, in the article's order. */
export const CHAPTERS: readonly Chapter[] = [leftChapter];

export function chapterById(id: ChapterId): Chapter {
  return CHAPTERS.find((c) => c.id === id) ?? leftChapter;
}
