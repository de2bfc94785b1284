import type { ChapterScene } from '../manifest';
import { unitFraming } from './framing';
import { UnitScene } from './UnitScene';

/** The unit chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: UnitScene,
  framing: unitFraming,
};
