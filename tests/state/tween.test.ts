import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { degToRad, normalizeVec3, vec3 } from '../../src/quaternion';
import {
  applyChoices,
  type Choices,
  choicesOf,
  defaultChoices,
  useStore,
} from '../../src/state/store';
import { animateTo } from '../../src/state/tween';

/**
 * A clock the test moves by hand: performance.now() and the time requestAnimationFrame passes
 * to its callbacks, with the callbacks queued until `frame` runs them. matchMedia answers the
 * reduced-motion query with `reducedMotion`.
 */
function stubAnimation(reducedMotion = false) {
  let now = 1000;
  let queued: FrameRequestCallback[] = [];
  vi.spyOn(performance, 'now').mockImplementation(() => now);
  vi.stubGlobal('requestAnimationFrame', (callback: FrameRequestCallback) => {
    queued.push(callback);
    return queued.length;
  });
  vi.stubGlobal('matchMedia', (query: string) => ({
    matches: reducedMotion && query.includes('prefers-reduced-motion: reduce'),
  }));
  return {
    /** Moves the clock on by `ms` and runs the callbacks that were waiting for a frame. */
    frame(ms = 16) {
      now += ms;
      const run = queued;
      queued = [];
      for (const callback of run) callback(now);
    },
    pending: () => queued.length,
  };
}

/** Runs frames until the animation asks for none (at most 10 s of them). */
function runToEnd(clock: ReturnType<typeof stubAnimation>, onFrame = () => {}) {
  for (let frames = 0; clock.pending() > 0 && frames < 625; frames++) {
    clock.frame();
    onFrame();
  }
  expect(clock.pending(), 'the animation ends').toBe(0);
}

const START: Choices = {
  ...defaultChoices('en'),
  chapter: 'left',
  phi: degToRad(170),
  theta: degToRad(10),
  n: vec3(0, 0, 1),
  m: vec3(1, 0, 0),
  camera: vec3(4, 0, 0),
};

const TARGET: Choices = {
  ...START,
  chapter: 'rotation',
  phi: degToRad(-170),
  theta: degToRad(80),
  n: normalizeVec3(vec3(1, 1, 0)),
  m: vec3(0, 1, 0),
  camera: vec3(0, 4, 0),
  frame: 'q',
  show: { ...START.show, axes: false },
};

beforeEach(() => applyChoices(START));

afterEach(() => {
  vi.restoreAllMocks();
  vi.unstubAllGlobals();
});

describe('animateTo', () => {
  it('ends exactly on the target, every choice of it', () => {
    const clock = stubAnimation();
    animateTo(TARGET);
    runToEnd(clock);
    expect(choicesOf(useStore.getState())).toEqual(TARGET);
  });

  it('is on its way between the start and the target for a while, not there at once', () => {
    const clock = stubAnimation();
    animateTo(TARGET);
    clock.frame(200);
    const s = useStore.getState();
    expect(s.theta).toBeGreaterThan(START.theta);
    expect(s.theta).toBeLessThan(TARGET.theta);
    expect(s.camera?.x).toBeGreaterThan(0);
    expect(s.camera?.y).toBeGreaterThan(0);
    // What cannot be in between switches at the start.
    expect(s.chapter).toBe('rotation');
    expect(s.frame).toBe('q');
    expect(s.show.axes).toBe(false);
    // The axis stays a unit vector on its way.
    expect(Math.hypot(s.n.x, s.n.y, s.n.z)).toBeCloseTo(1, 12);
  });

  it('turns φ the short way, across ±180°, never back through 0', () => {
    const clock = stubAnimation();
    animateTo(TARGET);
    const seen: number[] = [];
    runToEnd(clock, () => seen.push(useStore.getState().phi));
    expect(seen.length).toBeGreaterThan(5);
    // From 170° to −170° the short way is 20° through 180°, not 340° through 0°.
    for (const phi of seen) expect(Math.abs(phi)).toBeGreaterThanOrEqual(degToRad(170) - 1e-9);
  });

  it('jumps to the target at once when the reader asked for less motion', () => {
    const clock = stubAnimation(true);
    animateTo(TARGET);
    expect(choicesOf(useStore.getState())).toEqual(TARGET);
    expect(clock.pending()).toBe(0);
  });

  it('stops a running animation when it is called again, and ends on the new target', () => {
    const clock = stubAnimation();
    animateTo(TARGET);
    clock.frame(200);
    const second: Choices = { ...START, chapter: 'unit', phi: degToRad(45), theta: degToRad(-30) };
    animateTo(second);
    // Every store write from now on, not only the state after each frame.
    const written: Choices[] = [];
    const unsubscribe = useStore.subscribe((state) => written.push(choicesOf(state)));
    runToEnd(clock);
    unsubscribe();
    expect(choicesOf(useStore.getState())).toEqual(second);
    // None of them still goes to the first target (the chapter switches at a step's start).
    expect(written.length).toBeGreaterThan(5);
    expect(written.filter((choices) => choices.chapter !== 'unit')).toEqual([]);
  });
});
