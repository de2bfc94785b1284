import type { ChapterScene } from '../manifest';
import { AlgebraScene } from './AlgebraScene';
import { algebraFraming } from './framing';

/** The algebra chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: AlgebraScene,
  framing: algebraFraming,
};
