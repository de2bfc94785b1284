import type { ChapterParts } from '../manifest';
import { reciprocityFraming } from './framing';
import { ReciprocityControls } from './ReciprocityControls';
import { ReciprocityReadouts } from './ReciprocityReadouts';
import { ReciprocityScene } from './ReciprocityScene';
import { ReciprocityText } from './ReciprocityText';
import './reciprocity.css';

/** The reciprocity chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: ReciprocityScene,
  framing: reciprocityFraming,
  Controls: ReciprocityControls,
  Readouts: ReciprocityReadouts,
  Text: ReciprocityText,
};
