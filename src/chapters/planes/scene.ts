import type { ChapterScene } from '../manifest';
import { planesFraming } from './framing';
import { PlanesScene } from './PlanesScene';

/** The planes chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: PlanesScene,
  framing: planesFraming,
};
