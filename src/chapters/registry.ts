import type { ChapterId } from '../state/store';
import { algebraChapter } from './algebra';
import { complexChapter } from './complex';
import { exampleChapter } from './example';
import { framesChapter } from './frames';
import { leftChapter } from './left';
import { matricesChapter } from './matrices';
import { planesChapter } from './planes';
import { reciprocityChapter } from './reciprocity';
import { rightChapter } from './right';
import { rotationChapter } from './rotation';
import type { Chapter } from './types';
import { unitChapter } from './unit';

/** The chapters, in the article's order (the same order as CHAPTER_IDS). */
export const CHAPTERS: readonly Chapter[] = [
  complexChapter,
  algebraChapter,
  leftChapter,
  rightChapter,
  reciprocityChapter,
  framesChapter,
  planesChapter,
  rotationChapter,
  unitChapter,
  matricesChapter,
  exampleChapter,
];

export function chapterById(id: ChapterId): Chapter {
  return CHAPTERS.find((c) => c.id === id) ?? leftChapter;
}
