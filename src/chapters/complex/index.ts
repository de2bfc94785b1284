import type { Chapter } from '../types';

const Empty = () => null;

/** Complex numbers (§2). Not written yet: a placeholder that keeps the registry complete. */
export const complexChapter: Chapter = {
  id: 'complex',
  title: 'chapter.complex.title',
  short: 'chapter.complex.short',
  cite: 'chapter.complex.cite',
  sceneAlt: 'chapter.complex.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
