import type { ChapterParts } from '../manifest';
import { EulerCompact } from './EulerCompact';
import { EulerControls } from './EulerControls';
import { EulerReadouts } from './EulerReadouts';
import { EulerScene } from './EulerScene';
import { EulerText } from './EulerText';
import { eulerFraming } from './framing';
import './euler.css';

/** The Euler chapter's scene, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Scene: EulerScene,
  framing: eulerFraming,
  Controls: EulerControls,
  Compact: EulerCompact,
  Readouts: EulerReadouts,
  Text: EulerText,
};
