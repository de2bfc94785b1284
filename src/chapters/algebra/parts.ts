import type { ChapterParts } from '../manifest';
import { AlgebraControls } from './AlgebraControls';
import { AlgebraReadouts } from './AlgebraReadouts';
import { AlgebraText } from './AlgebraText';
import { UnitTable } from './UnitTable';
import './algebra.css';

/** The algebra chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: UnitTable,
  Controls: AlgebraControls,
  Readouts: AlgebraReadouts,
  Text: AlgebraText,
};
