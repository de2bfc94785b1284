import type { Chapter } from '../types';
import { RotationControls } from './RotationControls';
import { RotationReadouts } from './RotationReadouts';
import { RotationScene } from './RotationScene';
import { RotationText } from './RotationText';
import './rotation.css';

/** Rotation q p q⁻¹, §6 (6.24)–(6.29): the cone, the circle, the two steps and the double angle. */
export const rotationChapter: Chapter = {
  id: 'rotation',
  title: 'chapter.rotation.title',
  short: 'chapter.rotation.short',
  cite: 'chapter.rotation.cite',
  sceneAlt: 'chapter.rotation.alt',
  Scene: RotationScene,
  Controls: RotationControls,
  Readouts: RotationReadouts,
  Text: RotationText,
};
