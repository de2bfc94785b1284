import type { ChapterScene } from '../manifest';
import { sphereFraming } from './framing';
import { SphereScene } from './SphereScene';

/** The 3-sphere chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: SphereScene,
  framing: sphereFraming,
};
