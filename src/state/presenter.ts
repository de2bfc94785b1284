/**
 * Presenter mode: large type, a projector theme, fullscreen, and stepping through the lecture
 * sequence carried in the link. Its own small store: it is how the page is shown, not a choice
 * about q and p, so it is not written to the link.
 */
import { create } from 'zustand';
import { type LectureStep, readStep } from './lectureSteps';
import {
  applyChoices,
  type Choices,
  choicesOf,
  commitPlayhead,
  DEFAULT_TOGGLES,
  setSequence,
  useStore,
} from './store';
import { animateTo } from './tween';
import {
  choicesFromLink,
  MAX_LECTURE_STATES,
  MAX_SEQUENCE_LENGTH,
  parseUrl,
  serializeUrl,
} from './url';

interface PresenterState {
  readonly active: boolean;
  /** The step of the sequence shown last; −1 before the first. */
  readonly index: number;
}

export const usePresenter = create<PresenterState>()(() => ({ active: false, index: -1 }));

/**
 * The link of one state, without what belongs to the whole lecture (sequence, embedding). It
 * names its chapter, also when taken on the welcome page (the chapter the welcome leads to).
 */
export function stateLink(c: Choices): string {
  return serializeUrl({
    ...c,
    welcome: false,
    sequence: [],
    embed: false,
    embedControls: true,
    locked: false,
    // How the page looks belongs to the whole page, not to one step.
    theme: 'auto',
    transparent: false,
    scale: 1,
  });
}

/**
 * Adds the current state to the end of the sequence, unless it holds MAX_LECTURE_STATES already
 * or the link could not carry one more (MAX_SEQUENCE_LENGTH). Returns whether it was added.
 */
export function addCurrentToSequence(): boolean {
  if (useStore.getState().sequence.length >= MAX_LECTURE_STATES) return false;
  commitPlayhead();
  const s = useStore.getState();
  const next = [...s.sequence, stateLink(choicesOf(s))];
  if (next.join('|').length > MAX_SEQUENCE_LENGTH) return false;
  setSequence(next);
  return true;
}

export function clearSequence(): void {
  setSequence([]);
  usePresenter.setState({ index: -1 });
}

/**
 * Shows step `index` of the sequence, animating to it (or at once, with `jump`). Out-of-range
 * steps do nothing.
 */
export function goToStep(index: number, jump = false): void {
  const s = useStore.getState();
  const link = s.sequence[index];
  if (link === undefined) return;
  const { values } = parseUrl(readStep(link).state, DEFAULT_TOGGLES);
  const base = choicesOf(s);
  (jump ? applyChoices : animateTo)({
    ...choicesFromLink(values, s.lang),
    palette: s.palette,
    theme: s.theme,
    transparent: base.transparent,
    scale: base.scale,
    sequence: s.sequence,
    embed: base.embed,
    embedControls: base.embedControls,
    locked: base.locked,
    hostKeys: base.hostKeys,
  });
  usePresenter.setState({ index });
}

export function nextStep(): void {
  goToStep(usePresenter.getState().index + 1);
}

export function previousStep(): void {
  goToStep(Math.max(0, usePresenter.getState().index - 1));
}

/**
 * A lecture embed opens on its first step, whatever state its link was made in, so that the
 * first forward key goes on to step 2 and never jumps back.
 */
export function openLecture(): void {
  const s = useStore.getState();
  if (s.embed && s.sequence.length > 0 && usePresenter.getState().index < 0) goToStep(0, true);
}

/**
 * Turns presenter mode on or off, with fullscreen when the browser allows it. A lecture not yet
 * started starts on its first step, so the step shown and the picture agree.
 */
export function setPresenting(active: boolean): void {
  usePresenter.setState({ active });
  if (active && usePresenter.getState().index < 0) goToStep(0);
  const doc = document;
  if (active && !doc.fullscreenElement) doc.documentElement.requestFullscreen?.().catch(() => {});
  if (!active && doc.fullscreenElement) doc.exitFullscreen?.().catch(() => {});
}

/** The step shown now, with its title and note; null before the first or without a lecture. */
export function shownStep(sequence: readonly string[], index: number): LectureStep | null {
  const link = sequence[index];
  return link === undefined ? null : readStep(link);
}
