import type { ChapterParts } from '../manifest';
import { SphereControls } from './SphereControls';
import { SphereFigure } from './SphereFigure';
import { SphereReadouts } from './SphereReadouts';
import { SphereText } from './SphereText';
import './sphere.css';

/** The 3-sphere chapter's 2+2 figure, controls, readouts and text. */
export const parts: ChapterParts = {
  Figure: SphereFigure,
  Controls: SphereControls,
  Readouts: SphereReadouts,
  Text: SphereText,
};
