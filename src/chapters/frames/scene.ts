import type { ChapterScene } from '../manifest';
import { FramesScene } from './FramesScene';
import { framesFraming } from './framing';

/** The frames chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: FramesScene,
  framing: framesFraming,
};
