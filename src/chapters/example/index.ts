import type { Chapter } from '../types';
import { ExampleControls } from './ExampleControls';
import { ExampleReadouts } from './ExampleReadouts';
import { ExampleSteps } from './ExampleSteps';
import { ExampleText } from './ExampleText';
import './example.css';

/** Worked example (§7): the article's rotation step by step, and the half-angle note. */
export const exampleChapter: Chapter = {
  id: 'example',
  title: 'chapter.example.title',
  short: 'chapter.example.short',
  cite: 'chapter.example.cite',
  sceneAlt: 'chapter.example.alt',
  Figure: ExampleSteps,
  Controls: ExampleControls,
  Readouts: ExampleReadouts,
  Text: ExampleText,
};
