import type { ChapterParts } from '../manifest';
import { SlerpCompact } from './SlerpCompact';
import { SlerpControls } from './SlerpControls';
import { SlerpFigure } from './SlerpFigure';
import { SlerpFlat } from './SlerpFlat';
import { SlerpReadouts } from './SlerpReadouts';
import { SlerpText } from './SlerpText';
import './slerp.css';

/** The slerp chapter's speed plot, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: SlerpFigure,
  Controls: SlerpControls,
  Compact: SlerpCompact,
  Readouts: SlerpReadouts,
  Text: SlerpText,
  FlatScene: SlerpFlat,
};
