import type { Chapter } from '../types';

const Empty = () => null;

/** Rotation q p q⁻¹ (§6, (6.24)–(6.29)). Not written yet: a placeholder that keeps the registry complete. */
export const rotationChapter: Chapter = {
  id: 'rotation',
  title: 'chapter.rotation.title',
  short: 'chapter.rotation.short',
  cite: 'chapter.rotation.cite',
  sceneAlt: 'chapter.rotation.alt',
  Controls: Empty,
  Readouts: Empty,
  Text: Empty,
};
