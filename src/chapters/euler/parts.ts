import type { ChapterParts } from '../manifest';
import { EulerCompact } from './EulerCompact';
import { EulerControls } from './EulerControls';
import { EulerReadouts } from './EulerReadouts';
import { EulerText } from './EulerText';
import './euler.css';

/** The Euler chapter's controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Controls: EulerControls,
  Compact: EulerCompact,
  Readouts: EulerReadouts,
  Text: EulerText,
};
