import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { degToRad } from '../../src/quaternion';
import {
  addCurrentToSequence,
  clearSequence,
  goToStep,
  nextStep,
  previousStep,
  stateLink,
  usePresenter,
} from '../../src/state/presenter';
import {
  applyChoices,
  type Choices,
  DEFAULT_TOGGLES,
  defaultChoices,
  setChapter,
  setPhi,
  useStore,
} from '../../src/state/store';
import { parseUrl } from '../../src/state/url';

/** A lecture shown in an embed that cannot be changed: the parts a step's link leaves out. */
const LECTURE: Choices = {
  ...defaultChoices('en'),
  chapter: 'left',
  phi: degToRad(25),
  embed: true,
  embedControls: false,
  locked: true,
  sequence: ['v=1&ch=right&phi=10'],
};

const phiOfStep = (link: string | undefined) => parseUrl(link ?? '', DEFAULT_TOGGLES).values.phi;

beforeEach(() => {
  applyChoices(LECTURE);
  usePresenter.setState({ active: false, index: -1 });
  // Steps then jump at once (tests/state/tween.test.ts follows an animation frame by frame).
  vi.stubGlobal('matchMedia', (query: string) => ({
    matches: query.includes('prefers-reduced-motion: reduce'),
  }));
});

afterEach(() => vi.unstubAllGlobals());

describe('stateLink', () => {
  it('keeps the state of q and p and the chapter, and leaves out the lecture and the embedding', () => {
    const { values, issues } = parseUrl(stateLink(LECTURE), DEFAULT_TOGGLES);
    expect(issues).toEqual([]);
    expect(values.chapter).toBe('left');
    expect(values.phi).toBeCloseTo(degToRad(25), 9);
    expect(values.sequence).toBeUndefined();
    expect(values.embed).toBeUndefined();
    expect(values.embedControls).toBeUndefined();
    expect(values.locked).toBeUndefined();
  });
});

describe('the lecture sequence', () => {
  it('grows by the current state, one step at a time, and clears', () => {
    // A lecture is built where the parameters can be changed (a locked one refuses, lock.test.ts).
    applyChoices({ ...LECTURE, locked: false });
    clearSequence();
    expect(useStore.getState().sequence).toEqual([]);
    setPhi(degToRad(30));
    addCurrentToSequence();
    setChapter('rotation');
    setPhi(degToRad(-60));
    addCurrentToSequence();
    const steps = useStore.getState().sequence;
    expect(steps).toHaveLength(2);
    expect(phiOfStep(steps[0])).toBeCloseTo(degToRad(30), 9);
    expect(parseUrl(steps[1] ?? '', DEFAULT_TOGGLES).values.chapter).toBe('rotation');
    expect(phiOfStep(steps[1])).toBeCloseTo(degToRad(-60), 9);

    usePresenter.setState({ index: 1 });
    clearSequence();
    expect(useStore.getState().sequence).toEqual([]);
    expect(usePresenter.getState().index).toBe(-1);
  });
});

describe('stepping through the sequence', () => {
  const STEPS = ['v=1&ch=right&phi=10', 'v=1&ch=unit&phi=-40', 'v=1&ch=planes&phi=100'];
  beforeEach(() => applyChoices({ ...LECTURE, sequence: STEPS }));

  it('shows a step’s state and keeps the lecture, the language and the embedding', () => {
    applyChoices({ ...LECTURE, lang: 'ru', sequence: STEPS });
    goToStep(1);
    const s = useStore.getState();
    expect(usePresenter.getState().index).toBe(1);
    expect(s.chapter).toBe('unit');
    expect(s.phi).toBeCloseTo(degToRad(-40), 9);
    expect(s.lang).toBe('ru');
    expect(s.sequence).toEqual(STEPS);
    expect([s.embed, s.embedControls, s.locked]).toEqual([true, false, true]);
  });

  it('goes forward from before the first step to the last, and no further', () => {
    const chapters: string[] = [];
    for (let k = 0; k < 5; k++) {
      nextStep();
      chapters.push(useStore.getState().chapter);
    }
    expect(chapters).toEqual(['right', 'unit', 'planes', 'planes', 'planes']);
    expect(usePresenter.getState().index).toBe(2);
  });

  it('goes back to the first step, and no further; before any step, back is the first', () => {
    previousStep();
    expect(usePresenter.getState().index).toBe(0);
    expect(useStore.getState().chapter).toBe('right');
    goToStep(2);
    previousStep();
    expect(usePresenter.getState().index).toBe(1);
    expect(useStore.getState().chapter).toBe('unit');
    previousStep();
    previousStep();
    expect(usePresenter.getState().index).toBe(0);
    expect(useStore.getState().chapter).toBe('right');
  });

  it('does nothing for a step that does not exist', () => {
    goToStep(1);
    const before = useStore.getState();
    for (const index of [-1, 3, 99, 0.5, Number.NaN]) goToStep(index);
    expect(useStore.getState()).toBe(before);
    expect(usePresenter.getState().index).toBe(1);
  });
});

describe('a lecture holds at most MAX_LECTURE_STATES states', () => {
  it('adds no 21st state, so a lecture’s link always reopens', () => {
    applyChoices({ ...defaultChoices('en'), chapter: 'left' });
    clearSequence();
    for (let i = 0; i < 25; i += 1) {
      setPhi(degToRad(i));
      addCurrentToSequence();
    }
    const { sequence } = useStore.getState();
    expect(sequence).toHaveLength(20);
    expect(
      parseUrl(`seq=${encodeURIComponent(sequence.join('|'))}`, DEFAULT_TOGGLES).issues,
    ).toEqual([]);
  });
});
