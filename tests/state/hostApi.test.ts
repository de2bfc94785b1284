import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { degToRad } from '../../src/quaternion';
import { handleHostMessage } from '../../src/state/hostApi';
import { openLecture, usePresenter } from '../../src/state/presenter';
import { applyChoices, type Choices, defaultChoices, useStore } from '../../src/state/store';

const FIGURE: Choices = {
  ...defaultChoices('en'),
  chapter: 'left',
  phi: degToRad(25),
  embed: true,
  sequence: ['v=1&ch=left&phi=10', 'v=1&ch=right&phi=50', 'v=1&ch=left&phi=90'],
};
const ask = (message: Record<string, unknown>) =>
  handleHostMessage({ target: 'quaternion-geometry', ...message });
const phiDegrees = () => Math.round((useStore.getState().phi * 180) / Math.PI);

beforeEach(() => {
  applyChoices(FIGURE);
  usePresenter.setState({ active: false, index: -1 });
  // Steps and states then jump at once, as with reduced motion.
  vi.stubGlobal('matchMedia', (query: string) => ({
    matches: query.includes('prefers-reduced-motion: reduce'),
  }));
});

afterEach(() => vi.unstubAllGlobals());

describe('handleHostMessage', () => {
  it('names an unknown method, an unknown field or a bad value, and changes nothing', () => {
    const before = useStore.getState();
    expect(ask({ method: 'fly' })).toEqual({ ok: false, error: 'unknown method: fly' });
    expect(ask({ method: 'setState', query: 'phi=30', speed: 2 })).toEqual({
      ok: false,
      error: 'setState: unknown field speed',
    });
    expect(ask({ method: 'setState', query: 30 })).toMatchObject({ ok: false });
    expect(ask({ method: 'setState', query: 'phi=30&frame=sideways' })).toEqual({
      ok: false,
      error: 'setState: frame: no such frame',
    });
    expect(ask({ method: 'play', angle: 'psi' })).toMatchObject({ ok: false });
    expect(ask({ method: 'goto', step: 0 })).toMatchObject({ ok: false });
    expect(ask({ method: 'goto', step: 1.5 })).toMatchObject({ ok: false });
    expect(ask({ method: 'goto', step: 4 })).toEqual({
      ok: false,
      error: 'goto: step must be a whole number from 1 to 3',
    });
    expect(useStore.getState()).toBe(before);
    expect(usePresenter.getState().index).toBe(-1);
  });

  it('applies a state as a link would, keeping how the figure is embedded', () => {
    expect(ask({ method: 'setState', query: '?ch=right&phi=-60&embed=0' })).toMatchObject({
      ok: false,
    });
    expect(ask({ method: 'setState', query: '?ch=right&phi=-60' })).toEqual({ ok: true });
    const s = useStore.getState();
    expect(s.chapter).toBe('right');
    expect(phiDegrees()).toBe(-60);
    expect(s.embed).toBe(true);
    expect(s.sequence).toEqual(FIGURE.sequence);
  });

  it('plays and pauses, locked or not; a locked figure refuses a new state', () => {
    applyChoices({ ...FIGURE, locked: true });
    expect(ask({ method: 'setState', query: 'phi=70' })).toEqual({
      ok: false,
      error: 'setState: this figure is locked (lock=1)',
    });
    expect(phiDegrees()).toBe(25);
    expect(ask({ method: 'play' })).toEqual({ ok: true });
    expect(useStore.getState().playing).toEqual({ phi: true, theta: false });
    expect(ask({ method: 'play', angle: 'theta' })).toEqual({ ok: true });
    expect(ask({ method: 'pause', angle: 'phi' })).toEqual({ ok: true });
    expect(useStore.getState().playing).toEqual({ phi: false, theta: true });
    expect(ask({ method: 'pause' })).toEqual({ ok: true });
    expect(useStore.getState().playing).toEqual({ phi: false, theta: false });
  });

  it('steps a lecture, counted from 1, and refuses steps without one', () => {
    expect(ask({ method: 'goto', step: 2 })).toEqual({ ok: true });
    expect(usePresenter.getState().index).toBe(1);
    expect(useStore.getState().chapter).toBe('right');
    expect(ask({ method: 'next' })).toEqual({ ok: true });
    expect(phiDegrees()).toBe(90);
    expect(ask({ method: 'prev' })).toEqual({ ok: true });
    expect(phiDegrees()).toBe(50);
    applyChoices({ ...FIGURE, sequence: [] });
    expect(ask({ method: 'next' })).toEqual({
      ok: false,
      error: 'next: this figure has no lecture (seq=)',
    });
  });
});

describe('openLecture', () => {
  it('opens a lecture embed on its first step, and leaves a page without a lecture alone', () => {
    openLecture();
    expect(usePresenter.getState().index).toBe(0);
    expect(phiDegrees()).toBe(10);
    usePresenter.setState({ index: -1 });
    applyChoices({ ...FIGURE, sequence: [] });
    openLecture();
    expect(usePresenter.getState().index).toBe(-1);
    expect(phiDegrees()).toBe(25);
  });
});
