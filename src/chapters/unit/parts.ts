import type { ChapterParts } from '../manifest';
import { UnitControls } from './UnitControls';
import { UnitFigure } from './UnitFigure';
import { UnitReadouts } from './UnitReadouts';
import { UnitText } from './UnitText';
import './unit.css';

/** The unit chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: UnitFigure,
  Controls: UnitControls,
  Readouts: UnitReadouts,
  Text: UnitText,
};
