import type { ChapterScene } from '../manifest';
import { slerpFraming } from './framing';
import { SlerpScene } from './SlerpScene';

/** The slerp chapter's 3D scene, loaded apart from its panel: it needs three.js. */
export const scene: ChapterScene = {
  Scene: SlerpScene,
  framing: slerpFraming,
};
