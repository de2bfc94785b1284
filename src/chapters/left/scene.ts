import type { ChapterScene } from '../manifest';
import { leftFraming } from './framing';
import { LeftScene } from './LeftScene';

/** The left chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: LeftScene,
  framing: leftFraming,
};
