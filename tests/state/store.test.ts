import { beforeEach, describe, expect, it } from 'vitest';
import { degToRad, vec3 } from '../../src/quaternion';
import { selectDerived } from '../../src/state/derived';
import { advancePlayhead } from '../../src/state/playhead';
import {
  applyChoices,
  clearTraces,
  commitPlayhead,
  defaultChoices,
  resetChoices,
  setAxis,
  setChapter,
  setFrame,
  setPhi,
  setSpeed,
  setTheta,
  useStore,
} from '../../src/state/store';

beforeEach(() => applyChoices(defaultChoices('en')));

describe('the store', () => {
  it('wraps φ and extends the trace the short way across ±180°', () => {
    setPhi(degToRad(170));
    setPhi(degToRad(190));
    const { phi, phiTrace } = useStore.getState();
    expect(phi).toBeCloseTo(degToRad(-170), 12);
    expect(phiTrace.to).toBeCloseTo(degToRad(190), 9);
  });

  it('refuses a zero or non-finite axis and keeps the old one', () => {
    const before = useStore.getState().n;
    expect(setAxis('n', vec3(0, 0, 0))).toBe(false);
    expect(setAxis('n', vec3(Number.NaN, 0, 1))).toBe(false);
    expect(useStore.getState().n).toBe(before);
    expect(setAxis('n', vec3(0, 0, 2))).toBe(true);
    expect(useStore.getState().n).toEqual(vec3(0, 0, 1));
  });

  it('ignores non-finite angles', () => {
    const before = useStore.getState().phi;
    setPhi(Number.NaN);
    setTheta(Number.POSITIVE_INFINITY);
    expect(useStore.getState().phi).toBe(before);
  });

  it('restarts the θ trace when φ changes, and both when an axis changes', () => {
    setTheta(0.5);
    clearTraces();
    setTheta(0.7);
    expect(useStore.getState().thetaTrace).toMatchObject({ from: 0.5, to: 0.7 });
    setPhi(0.1);
    expect(useStore.getState().thetaTrace).toEqual({ from: 0.7, to: 0.7, last: 0.7 });
    setPhi(0.2);
    setAxis('m', vec3(1, 0, 0));
    expect(useStore.getState().phiTrace).toEqual({ from: 0.2, to: 0.2, last: 0.2 });
  });

  it('advances only the playing angles, by speed × time', () => {
    // In a chapter that plays both angles (the first chapter, the default, plays none).
    applyChoices({
      ...defaultChoices('en'),
      chapter: 'left',
      phi: 0,
      theta: 0,
      speed: 1,
      playing: { phi: false, theta: true },
    });
    // Five frames of 50 ms (one frame may advance time by at most 0.1 s).
    for (let i = 0; i < 5; i++) advancePlayhead(0.05);
    commitPlayhead();
    expect(useStore.getState().phi).toBe(0);
    expect(useStore.getState().theta).toBeCloseTo(0.25, 12);
    advancePlayhead(Number.NaN);
    commitPlayhead();
    expect(useStore.getState().theta).toBeCloseTo(0.25, 12);
  });

  it('restarts the trace when p changes and when asked', () => {
    setPhi(1);
    setPhi(2);
    setTheta(0.3);
    expect(useStore.getState().phiTrace).toEqual({ from: 2, to: 2, last: 2 });
    setPhi(2.5);
    clearTraces();
    expect(useStore.getState().phiTrace).toEqual({ from: 2.5, to: 2.5, last: 2.5 });
  });

  it('clamps the speed', () => {
    setSpeed(1000);
    expect(useStore.getState().speed).toBeCloseTo(2 * Math.PI, 12);
  });

  it('resets the choices but keeps the language and the palette', () => {
    applyChoices({ ...defaultChoices('ru'), phi: 1, palette: 'cb' });
    resetChoices();
    expect(useStore.getState().lang).toBe('ru');
    expect(useStore.getState().palette).toBe('cb');
    expect(useStore.getState().phi).toBe(defaultChoices('en').phi);
  });

  it('derives once per change of q and p', () => {
    const a = selectDerived(useStore.getState());
    expect(selectDerived(useStore.getState())).toBe(a);
    setPhi(0.5);
    expect(selectDerived(useStore.getState())).not.toBe(a);
  });

  it('opens every chapter in its own frame, and Reset goes back to it', () => {
    setChapter('left');
    setFrame('p');
    setChapter('planes');
    expect(useStore.getState().frame).toBe('q');
    setFrame('world');
    resetChoices();
    expect(useStore.getState().frame).toBe('q');
    setChapter('rotation');
    expect(useStore.getState().frame).toBe('world');
  });
});
