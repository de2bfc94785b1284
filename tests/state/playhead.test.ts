import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { vec3 } from '../../src/quaternion';
import {
  advancePlayhead,
  MAX_FRAME_SECONDS,
  playheadHeld,
  playheadValues,
  setPlayheadHeld,
  startSweep,
  stopSweep,
  subscribePlayhead,
  subscribePlayheadHeld,
  sweeping,
  withPlayhead,
} from '../../src/state/playhead';
import {
  type AppState,
  applyChoices,
  commitPlayhead,
  defaultChoices,
  setAxis,
  setChapter,
  setPhi,
  setPlaying,
  setSlice,
  setTheta,
  stepAngle,
  useStore,
} from '../../src/state/store';

/**
 * Starts from φ, θ at speed 1 rad/s with the given angles playing, in a chapter that plays both
 * (the first chapter, the default, plays none).
 */
function start(playing: AppState['playing'], phi = 0.5, theta = -0.5): void {
  applyChoices({ ...defaultChoices('en'), chapter: 'left', phi, theta, speed: 1, playing });
}

const live = () => withPlayhead(useStore.getState());

/** Counts the store's writes until the test ends. */
let stopCounting: (() => void) | undefined;
function countWrites(): { count: number } {
  const writes = { count: 0 };
  stopCounting = useStore.subscribe(() => {
    writes.count++;
  });
  return writes;
}
afterEach(() => stopCounting?.());
beforeEach(() => start({ phi: false, theta: false }));

describe('the playhead', () => {
  // Before the playhead, the store was written on every frame: 62 writes here.
  it('writes the store twice in a second of play: when it starts and when it pauses', () => {
    const writes = countWrites();
    setPlaying('phi', true);
    for (let i = 0; i < 60; i++) advancePlayhead(1 / 60);
    setPlaying('phi', false);
    expect(writes.count).toBeLessThanOrEqual(2);
    expect(useStore.getState().phi).toBeCloseTo(1.5, 12);
  });

  it('does not depend on the frame rate: 60 frames of 1/60 s go as far as 30 of 1/30 s', () => {
    start({ phi: true, theta: false });
    for (let i = 0; i < 60; i++) advancePlayhead(1 / 60);
    const at60 = live();
    start({ phi: true, theta: false });
    for (let i = 0; i < 30; i++) advancePlayhead(1 / 30);
    const at30 = live();
    expect(Math.abs(at60.phi - at30.phi)).toBeLessThan(1e-12);
    expect(Math.abs(at60.phiTrace.to - at30.phiTrace.to)).toBeLessThan(1e-12);
    expect(at60.phi).toBeCloseTo(1.5, 12);
  });

  it('takes at most 0.1 s of time in one frame, and no step for a clock that did not move', () => {
    start({ phi: true, theta: false });
    advancePlayhead(5);
    expect(live().phi).toBeCloseTo(0.5 + MAX_FRAME_SECONDS, 12);
    advancePlayhead(Number.POSITIVE_INFINITY);
    expect(live().phi).toBeCloseTo(0.5 + 2 * MAX_FRAME_SECONDS, 12);
    for (const dt of [0, -1, Number.NaN]) advancePlayhead(dt);
    expect(live().phi).toBeCloseTo(0.5 + 2 * MAX_FRAME_SECONDS, 12);
  });

  it('wraps a playing angle into (−π, π], while its trace goes on across ±π', () => {
    start({ phi: true, theta: false }, 3);
    for (let i = 0; i < 40; i++) {
      advancePlayhead(0.05);
      expect(live().phi).toBeGreaterThan(-Math.PI);
      expect(live().phi).toBeLessThanOrEqual(Math.PI);
    }
    expect(live().phi).toBeCloseTo(5 - 2 * Math.PI, 12);
    expect(live().phiTrace.from).toBeCloseTo(3, 12);
    expect(live().phiTrace.to).toBeCloseTo(5, 12);
  });

  it('leaves the store alone while it plays, and commits angle and trace on pause in one write', () => {
    start({ phi: true, theta: false });
    const before = useStore.getState();
    for (let i = 0; i < 10; i++) advancePlayhead(0.05);
    expect(useStore.getState()).toBe(before);
    expect(live().phi).toBeCloseTo(1, 12);
    const writes = countWrites();
    setPlaying('phi', false);
    expect(writes.count).toBe(1);
    const s = useStore.getState();
    expect(s.playing.phi).toBe(false);
    expect(s.phi).toBeCloseTo(1, 12);
    expect(s.phiTrace).toMatchObject({ from: 0.5, to: s.phi });
    expect(s.thetaTrace).toEqual({ from: -0.5, to: -0.5, last: -0.5 });
    // At rest the live state is the store's state itself.
    expect(playheadValues()).toBeNull();
    expect(live()).toBe(s);
  });

  it('moves both angles when both play, and restarts both traces', () => {
    start({ phi: true, theta: true });
    for (let i = 0; i < 4; i++) advancePlayhead(0.05);
    expect(live().phi).toBeCloseTo(0.7, 12);
    expect(live().theta).toBeCloseTo(-0.3, 12);
    expect(live().phiTrace).toEqual({ from: live().phi, to: live().phi, last: live().phi });
    expect(live().thetaTrace.to - live().thetaTrace.from).toBe(0);
  });

  it('tells its subscribers after each step, and nothing at rest', () => {
    let heard = 0;
    const stop = subscribePlayhead(() => {
      heard++;
    });
    advancePlayhead(0.05);
    expect(heard).toBe(0);
    start({ phi: true, theta: false });
    advancePlayhead(0.05);
    advancePlayhead(0.05);
    stop();
    advancePlayhead(0.05);
    expect(heard).toBe(2);
  });
});

describe('a user action while an angle plays', () => {
  beforeEach(() => {
    start({ phi: true, theta: false });
    for (let i = 0; i < 5; i++) advancePlayhead(0.05); // φ is at 0.75 now
  });

  it('setting the playing angle moves the playhead there', () => {
    setPhi(2);
    advancePlayhead(0.05);
    expect(live().phi).toBeCloseTo(2.05, 12);
  });

  it('setting the other angle keeps the playing one where it is, and restarts its trace', () => {
    setTheta(1);
    const s = useStore.getState();
    expect(s.phi).toBeCloseTo(0.75, 12);
    expect(s.phiTrace).toEqual({ from: s.phi, to: s.phi, last: s.phi });
    advancePlayhead(0.05);
    expect(live().phi).toBeCloseTo(0.8, 12);
    expect(live().theta).toBe(1);
  });

  it('setting an axis keeps the angle and restarts the traces there', () => {
    expect(setAxis('n', vec3(1, 0, 0))).toBe(true);
    const s = useStore.getState();
    expect(s.phi).toBeCloseTo(0.75, 12);
    expect(s.phiTrace.from).toBeCloseTo(0.75, 12);
    advancePlayhead(0.05);
    expect(live().phi).toBeCloseTo(0.8, 12);
  });

  it('a step of the angle goes from its live value', () => {
    stepAngle('phi', 0.25);
    expect(useStore.getState().phi).toBeCloseTo(1, 12);
  });

  it('a commit writes the live values and playback goes on from them', () => {
    commitPlayhead();
    expect(useStore.getState().phi).toBeCloseTo(0.75, 12);
    expect(useStore.getState().playing.phi).toBe(true);
    advancePlayhead(0.05);
    expect(live().phi).toBeCloseTo(0.8, 12);
  });

  it('starting the other angle keeps the first where it got to', () => {
    setPlaying('theta', true);
    expect(useStore.getState().phi).toBeCloseTo(0.75, 12);
    advancePlayhead(0.05);
    expect(live().phi).toBeCloseTo(0.8, 12);
    expect(live().theta).toBeCloseTo(-0.45, 12);
  });
});

describe('time held while the figure is off screen', () => {
  afterEach(() => setPlayheadHeld(false));

  it('keeps a playing angle where it is, still playing, and goes on once released', () => {
    start({ phi: true, theta: false }, 0.5);
    setPlayheadHeld(true);
    for (let i = 0; i < 60; i++) advancePlayhead(1 / 60);
    expect(live().phi).toBe(0.5);
    expect(useStore.getState().playing.phi).toBe(true);
    setPlayheadHeld(false);
    for (let i = 0; i < 30; i++) advancePlayhead(1 / 60);
    expect(live().phi).toBeCloseTo(1, 12);
  });

  it('tells its listeners of each change, and only of a change', () => {
    const heard: boolean[] = [];
    const stop = subscribePlayheadHeld(() => heard.push(playheadHeld()));
    setPlayheadHeld(true);
    setPlayheadHeld(true);
    setPlayheadHeld(false);
    stop();
    setPlayheadHeld(true);
    expect(heard).toEqual([true, false]);
  });
});

describe('a sweep: a chapter’s number that time moves there and back', () => {
  const COVER = { view: 'ball', half: false, shrink: 0 };
  const committed: number[] = [];
  const begin = (from: number) =>
    startSweep({
      slice: 'cover',
      key: 'shrink',
      defaults: COVER,
      from,
      rate: 0.25,
      commit: (value) => {
        committed.push(value);
        setSlice('cover', { ...COVER, shrink: value });
      },
    });
  const shrinkOf = (s: AppState) => (s.slices.cover as typeof COVER | undefined)?.shrink;

  beforeEach(() => {
    committed.length = 0;
    applyChoices({ ...defaultChoices('en'), chapter: 'cover', speed: 1 });
  });
  afterEach(() => stopSweep());

  it('lays its value over the slice in the live state, and never writes the store while it runs', () => {
    const writes = countWrites();
    begin(0.2);
    expect(sweeping()).toBe('cover.shrink');
    expect(shrinkOf(live())).toBeCloseTo(0.2, 12);
    for (let i = 0; i < 10; i++) advancePlayhead(0.1);
    expect(shrinkOf(live())).toBeCloseTo(0.45, 12);
    // The slice's other choices are its own (the defaults here), and the store has no shrink.
    expect((live().slices.cover as typeof COVER).view).toBe('ball');
    expect(shrinkOf(useStore.getState())).toBeUndefined();
    expect(writes.count).toBe(0);
  });

  it('turns back at 1 and at 0, and the page’s speed scales it', () => {
    begin(0.9);
    // 0.025 a step (0.25 a second for 0.1 s): 0.925, 0.95, 0.975, 1, and then back from 1.025.
    for (let i = 0; i < 5; i++) advancePlayhead(0.1);
    expect(shrinkOf(live())).toBeCloseTo(0.975, 12);
    useStore.setState({ speed: 2 });
    advancePlayhead(0.1);
    expect(shrinkOf(live())).toBeCloseTo(0.925, 12);
    stopSweep();
    // At speed 2, 0.05 a step: from 1 it runs down first, and turns back 0.05 past 0.
    begin(1);
    advancePlayhead(0.1);
    expect(shrinkOf(live())).toBeCloseTo(0.95, 12);
    for (let i = 0; i < 10; i++) advancePlayhead(0.1);
    expect(shrinkOf(live())).toBeCloseTo(0.45, 12);
    for (let i = 0; i < 10; i++) advancePlayhead(0.1);
    expect(shrinkOf(live())).toBeCloseTo(0.05, 12);
  });

  it('commits where it stopped, once, and then the store has it', () => {
    begin(0);
    advancePlayhead(0.1);
    stopSweep();
    expect(committed).toEqual([0.025]);
    expect(sweeping()).toBeNull();
    expect(shrinkOf(useStore.getState())).toBeCloseTo(0.025, 12);
    expect(live()).toBe(useStore.getState());
    stopSweep();
    expect(committed).toHaveLength(1);
  });

  it('stands still while time is held', () => {
    begin(0.5);
    setPlayheadHeld(true);
    advancePlayhead(0.1);
    expect(shrinkOf(live())).toBeCloseTo(0.5, 12);
    setPlayheadHeld(false);
  });

  it('ends without a commit when its own value is written (a slider, a link)', () => {
    begin(0.5);
    advancePlayhead(0.1);
    setSlice('cover', { ...COVER, shrink: 0.8 });
    expect(sweeping()).toBeNull();
    expect(committed).toEqual([]);
    expect(shrinkOf(live())).toBe(0.8);
  });

  it('stops on another chapter and commits where it was, after that write', async () => {
    begin(0.5);
    advancePlayhead(0.1);
    setChapter('left');
    expect(sweeping()).toBeNull();
    await Promise.resolve();
    expect(committed).toEqual([0.525]);
    expect(useStore.getState().chapter).toBe('left');
  });
});
