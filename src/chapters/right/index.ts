import type { Chapter } from '../types';

const Empty = () => null;

/** Right multiplication (§6, (6.19)–(6.23)). Not written yet: a placeholder that keeps the registry complete. */
export const rightChapter: Chapter = {
  id: 'right',
  title: 'chapter.right.title',
  short: 'chapter.right.short',
  cite: 'chapter.right.cite',
  sceneAlt: 'chapter.right.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
