import type { Chapter } from '../types';
import { UnitControls } from './UnitControls';
import { UnitFigure } from './UnitFigure';
import { UnitReadouts } from './UnitReadouts';
import { UnitScene } from './UnitScene';
import { UnitText } from './UnitText';
import './unit.css';

/** Unit quaternions, §6 (6.1), (6.31): q as a point of the unit ball (3+1), and q beside −q. */
export const unitChapter: Chapter = {
  id: 'unit',
  title: 'chapter.unit.title',
  short: 'chapter.unit.short',
  cite: 'chapter.unit.cite',
  sceneAlt: 'chapter.unit.alt',
  Scene: UnitScene,
  Figure: UnitFigure,
  Controls: UnitControls,
  Readouts: UnitReadouts,
  Text: UnitText,
};
