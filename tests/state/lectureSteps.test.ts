import fc from 'fast-check';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { degToRad } from '../../src/quaternion';
import {
  MAX_STEP_NOTE,
  MAX_STEP_TITLE,
  moveItem,
  readStep,
  stepFits,
  writeStep,
} from '../../src/state/lectureSteps';
import { addCurrentToSequence, goToStep, shownStep, usePresenter } from '../../src/state/presenter';
import {
  applyChoices,
  DEFAULT_TOGGLES,
  defaultChoices,
  setSequence,
  useStore,
} from '../../src/state/store';
import { MAX_SEQUENCE_LENGTH, parseUrl, serializeUrl } from '../../src/state/url';

const STATE = 'v=1&ch=left&lang=en&phi=10&n=0,0,1';

describe('a lecture step’s title and note', () => {
  it('travel with the step’s link and come back as written, in any script', () => {
    const link = writeStep({
      state: STATE,
      title: 'Цилиндр: q p',
      note: 'Line one\nline two | & = ?',
    });
    expect(readStep(link)).toEqual({
      state: STATE,
      title: 'Цилиндр: q p',
      note: 'Line one\nline two | & = ?',
    });
    // The separator of steps never appears raw inside one.
    expect(link).not.toContain('|');
  });

  it('round-trips any text that is already tidy', () => {
    const tidyTitle = fc
      .string({ unit: 'grapheme', maxLength: MAX_STEP_TITLE })
      .map((s) =>
        s
          .replace(/\p{Cc}/gu, ' ')
          .replace(/\s+/g, ' ')
          .trim(),
      )
      .filter((s) => [...s].length <= MAX_STEP_TITLE);
    fc.assert(
      fc.property(tidyTitle, (title) => {
        expect(readStep(writeStep({ state: STATE, title, note: '' })).title).toBe(title);
      }),
    );
  });

  it('drop control characters, trim, and are cut to their lengths', () => {
    const step = readStep(
      writeStep({
        state: STATE,
        title: `  a\u0000b\tc  ${'x'.repeat(200)}`,
        note: `\u0007 note\r\n${'y'.repeat(1000)}`,
      }),
    );
    expect(step.title.startsWith('a b c x')).toBe(true);
    expect([...step.title]).toHaveLength(MAX_STEP_TITLE);
    expect(step.note.startsWith('note\n')).toBe(true);
    expect([...step.note]).toHaveLength(MAX_STEP_NOTE);
  });

  it('keep a trailing blank while typed (tidy: false), so that a second word can begin', () => {
    expect(readStep(writeStep({ state: STATE, title: 'Two ', note: '' }, false)).title).toBe('Two');
    expect(
      new URLSearchParams(writeStep({ state: STATE, title: 'Two ', note: '' }, false)).get('title'),
    ).toBe('Two ');
  });

  it('are left out of the link when empty', () => {
    expect(writeStep({ state: STATE, title: ' ', note: '' })).toBe(STATE);
  });
});

describe('a lecture in a link', () => {
  const seq = (...steps: string[]) => `seq=${encodeURIComponent(steps.join('|'))}`;

  it('accepts steps with titles and notes, which are not state', () => {
    const titled = writeStep({ state: STATE, title: 'First', note: 'Watch qp.' });
    const { values, issues } = parseUrl(seq(titled, 'v=1&ch=right&phi=20'), DEFAULT_TOGGLES);
    expect(issues).toEqual([]);
    expect(values.sequence).toEqual([titled, 'v=1&ch=right&phi=20']);
  });

  it('refuses, naming the limits, a step whose title or note is longer than they allow', () => {
    const long = `${STATE}&title=${encodeURIComponent('t'.repeat(MAX_STEP_TITLE + 1))}`;
    expect(stepFits(long)).toBe(false);
    const { values, issues } = parseUrl(seq(long), DEFAULT_TOGGLES);
    expect(values.sequence).toBeUndefined();
    expect(issues).toEqual([
      {
        param: 'seq',
        reason: 'url.stepTooLong',
        vars: { title: String(MAX_STEP_TITLE), note: String(MAX_STEP_NOTE) },
      },
    ]);
  });

  it('still refuses a step whose state is not a clean link', () => {
    const { issues } = parseUrl(seq(`${STATE}&phi=abc&title=x`), DEFAULT_TOGGLES);
    expect(issues.map((i) => i.reason)).toEqual(['url.badSequence']);
  });
});

describe('stepping through a titled lecture', () => {
  beforeEach(() => {
    applyChoices({ ...defaultChoices('en'), chapter: 'complex', sequence: [] });
    usePresenter.setState({ active: false, index: -1 });
    vi.stubGlobal('matchMedia', (query: string) => ({
      matches: query.includes('prefers-reduced-motion: reduce'),
    }));
  });
  afterEach(() => vi.unstubAllGlobals());

  it('shows the step’s state, and its title and note beside it', () => {
    const titled = writeStep({ state: 'v=1&ch=right&phi=20', title: 'Right', note: 'θ turns.' });
    setSequence([titled]);
    goToStep(0, true);
    const s = useStore.getState();
    expect(s.chapter).toBe('right');
    expect(s.phi).toBeCloseTo(degToRad(20), 12);
    expect(shownStep(s.sequence, 0)).toEqual({
      state: 'v=1&ch=right&phi=20',
      title: 'Right',
      note: 'θ turns.',
    });
    expect(shownStep(s.sequence, -1)).toBeNull();
  });

  it('adds no step that the link could not carry', () => {
    // Each Cyrillic letter takes six characters in a link: a few such notes nearly fill it,
    // and notes of plain letters fill it to within 60 characters.
    const huge = writeStep({ state: STATE, title: '', note: 'ж'.repeat(MAX_STEP_NOTE) });
    const filling: string[] = [];
    const room = () => MAX_SEQUENCE_LENGTH - filling.join('|').length - 1;
    while (room() > huge.length) filling.push(huge);
    while (room() > 60) {
      const bare = writeStep({ state: STATE, title: '', note: 'a' }).length;
      filling.push(
        writeStep({
          state: STATE,
          title: '',
          note: 'a'.repeat(Math.min(MAX_STEP_NOTE, room() - bare - 40)),
        }),
      );
    }
    expect(room()).toBeGreaterThanOrEqual(0);
    setSequence(filling);
    expect(addCurrentToSequence()).toBe(false);
    expect(useStore.getState().sequence).toHaveLength(filling.length);
    setSequence(filling.slice(1));
    expect(addCurrentToSequence()).toBe(true);
    expect(useStore.getState().sequence).toHaveLength(filling.length);
    // What was added reads back from the page's link.
    expect(parseUrl(serializeUrl(useStore.getState()), DEFAULT_TOGGLES).issues).toEqual([]);
  });
});

describe('moveItem', () => {
  it('moves one item and keeps the others in order; out of range is no move', () => {
    expect(moveItem(['a', 'b', 'c'], 0, 2)).toEqual(['b', 'c', 'a']);
    expect(moveItem(['a', 'b', 'c'], 2, 0)).toEqual(['c', 'a', 'b']);
    expect(moveItem(['a', 'b', 'c'], 1, 9)).toEqual(['a', 'c', 'b']);
    expect(moveItem(['a', 'b', 'c'], 5, 0)).toEqual(['a', 'b', 'c']);
  });

  it('is a permutation', () => {
    fc.assert(
      fc.property(fc.array(fc.integer()), fc.nat(20), fc.nat(20), (items, from, to) => {
        expect([...moveItem(items, from, to)].sort()).toEqual([...items].sort());
      }),
    );
  });
});
