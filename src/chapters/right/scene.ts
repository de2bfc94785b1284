import type { ChapterScene } from '../manifest';
import { rightFraming } from './framing';
import { RightScene } from './RightScene';

/** The right chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: RightScene,
  framing: rightFraming,
};
