import type { Chapter } from '../types';

const Empty = () => null;

/** Reciprocity (§6, (6.19)–(6.23)). Not written yet: a placeholder that keeps the registry complete. */
export const reciprocityChapter: Chapter = {
  id: 'reciprocity',
  title: 'chapter.reciprocity.title',
  short: 'chapter.reciprocity.short',
  cite: 'chapter.reciprocity.cite',
  sceneAlt: 'chapter.reciprocity.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
