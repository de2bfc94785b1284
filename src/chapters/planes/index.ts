import type { Chapter } from '../types';

const Empty = () => null;

/** 2+2 planes (§6, (6.7)–(6.8), (6.18)). Not written yet: a placeholder that keeps the registry complete. */
export const planesChapter: Chapter = {
  id: 'planes',
  title: 'chapter.planes.title',
  short: 'chapter.planes.short',
  cite: 'chapter.planes.cite',
  sceneAlt: 'chapter.planes.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
