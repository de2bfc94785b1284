import type { ChapterScene } from '../manifest';
import { CoverScene } from './CoverScene';
import { coverFraming } from './framing';

/** The double-cover chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: CoverScene,
  framing: coverFraming,
};
