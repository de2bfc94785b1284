import type { ChapterParts } from '../manifest';
import { PlanesControls } from './PlanesControls';
import { PlanesFigure } from './PlanesFigure';
import { PlanesReadouts } from './PlanesReadouts';
import { PlanesText } from './PlanesText';
import './planes.css';

/** The planes chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: PlanesFigure,
  Controls: PlanesControls,
  Readouts: PlanesReadouts,
  Text: PlanesText,
};
