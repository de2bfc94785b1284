import type { Chapter } from '../types';

const Empty = () => null;

/** Worked example (§7). Not written yet: a placeholder that keeps the registry complete. */
export const exampleChapter: Chapter = {
  id: 'example',
  title: 'chapter.example.title',
  short: 'chapter.example.short',
  cite: 'chapter.example.cite',
  sceneAlt: 'chapter.example.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
