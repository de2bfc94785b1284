import type { ChapterParts } from '../manifest';
import { CoverControls } from './CoverControls';
import { CoverFigure } from './CoverFigure';
import { CoverReadouts } from './CoverReadouts';
import { CoverScene } from './CoverScene';
import { CoverText } from './CoverText';
import { coverFraming } from './framing';
import './cover.css';

/** The double-cover chapter's scene, circle figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: CoverScene,
  framing: coverFraming,
  Figure: CoverFigure,
  Controls: CoverControls,
  Readouts: CoverReadouts,
  Text: CoverText,
};
