import type { ChapterParts } from '../manifest';
import { ComplexCompact } from './ComplexCompact';
import { ComplexControls } from './ComplexControls';
import { ComplexPlane } from './ComplexPlane';
import { ComplexReadouts } from './ComplexReadouts';
import { ComplexText } from './ComplexText';
import './complex.css';

/** The complex chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: ComplexPlane,
  Controls: ComplexControls,
  Compact: ComplexCompact,
  Readouts: ComplexReadouts,
  Text: ComplexText,
};
