import type { ChapterParts } from '../manifest';
import { ReciprocityControls } from './ReciprocityControls';
import { ReciprocityReadouts } from './ReciprocityReadouts';
import { ReciprocityText } from './ReciprocityText';
import './reciprocity.css';

/** The reciprocity chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Controls: ReciprocityControls,
  Readouts: ReciprocityReadouts,
  Text: ReciprocityText,
};
