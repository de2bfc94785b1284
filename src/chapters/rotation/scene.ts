import type { ChapterScene } from '../manifest';
import { rotationFraming } from './framing';
import { RotationScene } from './RotationScene';

/** The rotation chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: RotationScene,
  framing: rotationFraming,
};
