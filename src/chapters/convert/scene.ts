import type { ChapterScene } from '../manifest';
import { ConvertScene } from './ConvertScene';
import { convertFraming } from './framing';

/** The converter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: ConvertScene,
  framing: convertFraming,
};
