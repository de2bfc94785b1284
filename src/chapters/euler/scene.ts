import type { ChapterScene } from '../manifest';
import { EulerScene } from './EulerScene';
import { eulerFraming } from './framing';

/** The Euler chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: EulerScene,
  framing: eulerFraming,
};
