import type { ChapterParts } from '../manifest';
import { CoverControls } from './CoverControls';
import { CoverFigure } from './CoverFigure';
import { CoverReadouts } from './CoverReadouts';
import { CoverText } from './CoverText';
import './cover.css';

/** The double-cover chapter's circle figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: CoverFigure,
  Controls: CoverControls,
  Readouts: CoverReadouts,
  Text: CoverText,
};
