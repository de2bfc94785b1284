import type { Chapter } from '../types';
import { PlanesControls } from './PlanesControls';
import { PlanesFigure } from './PlanesFigure';
import { PlanesReadouts } from './PlanesReadouts';
import { PlanesScene } from './PlanesScene';
import { PlanesText } from './PlanesText';
import './planes.css';

/**
 * 2+2 planes, §6 (6.7)–(6.8), (6.18): the (w, z) and (x, y) parts of q, p and qp, drawn flat
 * below the 3D view of the same state. In the q-frame both planes of qp turn by φ.
 */
export const planesChapter: Chapter = {
  id: 'planes',
  title: 'chapter.planes.title',
  short: 'chapter.planes.short',
  cite: 'chapter.planes.cite',
  sceneAlt: 'chapter.planes.alt',
  Scene: PlanesScene,
  Figure: PlanesFigure,
  Controls: PlanesControls,
  Readouts: PlanesReadouts,
  Text: PlanesText,
};
