import { beforeEach, describe, expect, it } from 'vitest';
import { degToRad } from '../../src/quaternion';
import { playableAngles } from '../../src/state/chapters';
import { advancePlayhead, playheadValues } from '../../src/state/playhead';
import {
  applyChoices,
  defaultChoices,
  setChapter,
  setPlaying,
  useStore,
} from '../../src/state/store';

/** Left multiplication at φ = 0, turning at 1 rad/s. */
beforeEach(() => applyChoices({ ...defaultChoices('en'), chapter: 'left', phi: 0, speed: 1 }));

describe('what plays is what the chapter can pause', () => {
  it('is declared by each chapter: none in the 2D chapters without angle controls', () => {
    expect(playableAngles('complex')).toEqual([]);
    expect(playableAngles('example')).toEqual([]);
    expect(playableAngles('left')).toEqual(['phi', 'theta']);
  });

  it('pauses φ on leaving for a chapter with no control for it, where φ had got to', () => {
    setPlaying('phi', true);
    for (let i = 0; i < 5; i++) advancePlayhead(0.1);
    setChapter('complex');
    const s = useStore.getState();
    expect(s.chapter).toBe('complex');
    expect(s.playing).toEqual({ phi: false, theta: false });
    expect(s.phi).toBeCloseTo(0.5, 12);
    expect(playheadValues()).toBeNull();
  });

  it('lets φ play on into a chapter that has its control', () => {
    setPlaying('phi', true);
    advancePlayhead(0.1);
    setChapter('rotation');
    expect(useStore.getState().playing.phi).toBe(true);
    expect(playheadValues()?.phi).toBeCloseTo(0.1, 12);
  });

  it('does not start an angle in a chapter that cannot pause it (Space in Complex numbers)', () => {
    setChapter('complex');
    setPlaying('phi', true);
    expect(useStore.getState().playing.phi).toBe(false);
  });

  it('does not play from a link that opens such a chapter', () => {
    applyChoices({
      ...defaultChoices('en'),
      chapter: 'example',
      phi: degToRad(70),
      playing: { phi: true, theta: true },
    });
    expect(useStore.getState().playing).toEqual({ phi: false, theta: false });
  });
});
