import type { Chapter } from '../types';

const Empty = () => null;

/** Unit quaternions (§6, (6.1), (6.31)). Not written yet: a placeholder that keeps the registry complete. */
export const unitChapter: Chapter = {
  id: 'unit',
  title: 'chapter.unit.title',
  short: 'chapter.unit.short',
  cite: 'chapter.unit.cite',
  sceneAlt: 'chapter.unit.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
