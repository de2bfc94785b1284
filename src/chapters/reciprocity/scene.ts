import type { ChapterScene } from '../manifest';
import { reciprocityFraming } from './framing';
import { ReciprocityScene } from './ReciprocityScene';

/** The reciprocity chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: ReciprocityScene,
  framing: reciprocityFraming,
};
