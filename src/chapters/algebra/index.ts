import type { Chapter } from '../types';

const Empty = () => null;

/** Algebra (§4–5, (4.1)–(5.11)). Not written yet: a placeholder that keeps the registry complete. */
export const algebraChapter: Chapter = {
  id: 'algebra',
  title: 'chapter.algebra.title',
  short: 'chapter.algebra.short',
  cite: 'chapter.algebra.cite',
  sceneAlt: 'chapter.algebra.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
