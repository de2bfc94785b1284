import type { Chapter } from '../types';

const Empty = () => null;

/** Special frames (§6, (6.9)–(6.17)). Not written yet: a placeholder that keeps the registry complete. */
export const framesChapter: Chapter = {
  id: 'frames',
  title: 'chapter.frames.title',
  short: 'chapter.frames.short',
  cite: 'chapter.frames.cite',
  sceneAlt: 'chapter.frames.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
