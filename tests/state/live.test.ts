import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { LIVE_DOM_INTERVAL_MS, liveSnapshot } from '../../src/state/live';
import { advancePlayhead } from '../../src/state/playhead';
import {
  applyChoices,
  defaultChoices,
  setPhi,
  setPlaying,
  setTheta,
  useStore,
} from '../../src/state/store';

let clock = 0;
beforeEach(() => {
  clock = 1000;
  vi.spyOn(performance, 'now').mockImplementation(() => clock);
  // In a chapter that plays both angles (the first chapter, the default, plays none).
  applyChoices({ ...defaultChoices('en'), chapter: 'left', phi: 0, theta: 0, speed: 1 });
});
afterEach(() => vi.restoreAllMocks());

/** One frame of `ms` milliseconds. */
function frame(ms: number): void {
  clock += ms;
  advancePlayhead(ms / 1000);
}

describe('the state as the DOM shows it', () => {
  it('is the store itself at rest, change for change', () => {
    expect(liveSnapshot()).toBe(useStore.getState());
    for (const phi of [0.1, 0.2, 0.3]) {
      setPhi(phi);
      expect(liveSnapshot()).toBe(useStore.getState());
    }
  });

  it('follows a playing angle at most once every LIVE_DOM_INTERVAL_MS', () => {
    setPlaying('phi', true);
    const frames = Math.floor(LIVE_DOM_INTERVAL_MS / 20);
    const shownAtStart = liveSnapshot();
    for (let i = 1; i < frames; i++) {
      frame(20);
      expect(liveSnapshot()).toBe(shownAtStart);
    }
    frame(20);
    frame(20);
    expect(liveSnapshot()).not.toBe(shownAtStart);
    expect(liveSnapshot().phi).toBeCloseTo(((frames + 1) * 20) / 1000, 12);
    expect(useStore.getState().phi).toBe(0);
  });

  it('shows a user action at once while an angle plays, with the playing angle where it is', () => {
    setPlaying('phi', true);
    frame(20);
    frame(20);
    setTheta(1);
    expect(liveSnapshot().theta).toBe(1);
    expect(liveSnapshot().phi).toBeCloseTo(0.04, 12);
  });

  it('is the store itself again once playback pauses', () => {
    setPlaying('phi', true);
    frame(20);
    setPlaying('phi', false);
    expect(liveSnapshot()).toBe(useStore.getState());
    expect(liveSnapshot().phi).toBeCloseTo(0.02, 12);
  });
});
