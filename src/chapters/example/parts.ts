import type { ChapterParts } from '../manifest';
import { ExampleControls } from './ExampleControls';
import { ExampleReadouts } from './ExampleReadouts';
import { ExampleSteps } from './ExampleSteps';
import { ExampleText } from './ExampleText';
import './example.css';

/** The example chapter's figure, controls, readouts and text: loaded the first time it is shown. */
export const parts: ChapterParts = {
  Figure: ExampleSteps,
  Controls: ExampleControls,
  Readouts: ExampleReadouts,
  Text: ExampleText,
};
