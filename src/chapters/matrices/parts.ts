import type { ChapterParts } from '../manifest';
import { MatricesControls } from './MatricesControls';
import { MatricesFigure } from './MatricesFigure';
import { MatricesReadouts } from './MatricesReadouts';
import { MatricesText } from './MatricesText';
import './matrices.css';

/** The matrices chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: MatricesFigure,
  Controls: MatricesControls,
  Readouts: MatricesReadouts,
  Text: MatricesText,
};
