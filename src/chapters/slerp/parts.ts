import type { ChapterParts } from '../manifest';
import { slerpFraming } from './framing';
import { SlerpCompact } from './SlerpCompact';
import { SlerpControls } from './SlerpControls';
import { SlerpFigure } from './SlerpFigure';
import { SlerpFlat } from './SlerpFlat';
import { SlerpReadouts } from './SlerpReadouts';
import { SlerpScene } from './SlerpScene';
import { SlerpText } from './SlerpText';
import './slerp.css';

/** The slerp chapter's scene, speed plot, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: SlerpScene,
  framing: slerpFraming,
  Figure: SlerpFigure,
  Controls: SlerpControls,
  Compact: SlerpCompact,
  Readouts: SlerpReadouts,
  Text: SlerpText,
  FlatScene: SlerpFlat,
};
