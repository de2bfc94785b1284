import type { Chapter } from '../types';

const Empty = () => null;

/** Matrices (preamble, (6.4)–(6.6)). Not written yet: a placeholder that keeps the registry complete. */
export const matricesChapter: Chapter = {
  id: 'matrices',
  title: 'chapter.matrices.title',
  short: 'chapter.matrices.short',
  cite: 'chapter.matrices.cite',
  sceneAlt: 'chapter.matrices.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
