import type { ChapterParts } from '../manifest';
import { sphereFraming } from './framing';
import { SphereControls } from './SphereControls';
import { SphereFigure } from './SphereFigure';
import { SphereReadouts } from './SphereReadouts';
import { SphereScene } from './SphereScene';
import { SphereText } from './SphereText';
import './sphere.css';

/** The 3-sphere chapter's scene, 2+2 figure, controls, readouts and text. */
export const parts: ChapterParts = {
  Scene: SphereScene,
  framing: sphereFraming,
  Figure: SphereFigure,
  Controls: SphereControls,
  Readouts: SphereReadouts,
  Text: SphereText,
};
