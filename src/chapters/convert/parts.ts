import type { ChapterParts } from '../manifest';
import { ConvertControls } from './ConvertControls';
import { ConvertReadouts } from './ConvertReadouts';
import { ConvertScene } from './ConvertScene';
import { ConvertText } from './ConvertText';
import { convertFraming } from './framing';
import './convert.css';

/** The converter's scene, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: ConvertScene,
  framing: convertFraming,
  Controls: ConvertControls,
  Readouts: ConvertReadouts,
  Text: ConvertText,
};
