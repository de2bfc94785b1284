import type { ChapterParts } from '../manifest';
import { ConvertControls } from './ConvertControls';
import { ConvertReadouts } from './ConvertReadouts';
import { ConvertText } from './ConvertText';
import './convert.css';

/** The converter's controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Controls: ConvertControls,
  Readouts: ConvertReadouts,
  Text: ConvertText,
};
