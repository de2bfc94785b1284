import { beforeEach, describe, expect, it } from 'vitest';
import { degToRad, vec3 } from '../../src/quaternion';
import { PRESETS } from '../../src/state/presets';
import {
  applyChoices,
  defaultChoices,
  patchChoices,
  requestFraming,
  resetChoices,
  setAxis,
  setCamera,
  setChapter,
  setFrame,
  setPhi,
  setPlaying,
  setTheta,
  useStore,
} from '../../src/state/store';

const ORBIT = vec3(0, -5, 2);
const state = () => useStore.getState();

beforeEach(() => {
  applyChoices({ ...defaultChoices('en'), chapter: 'left' });
  setCamera(ORBIT);
});

describe('when the view is framed anew', () => {
  it.each([
    ['another chapter', () => setChapter('right')],
    ['another frame', () => setFrame('q')],
    ['a preset', () => patchChoices(PRESETS[0]?.choices ?? {})],
    ['a reset', () => resetChoices()],
    ['Reset view', () => requestFraming()],
  ])('%s asks for it and lets an orbit go', (_, act) => {
    const before = state().reframe;
    act();
    expect(state().reframe).toBe(before + 1);
    expect(state().camera).toBeNull();
  });

  it('a state from a link or a lecture step asks for it, with the camera the link holds', () => {
    const before = state().reframe;
    applyChoices({ ...defaultChoices('en'), chapter: 'left', camera: vec3(1, -4, 2) });
    expect(state().reframe).toBe(before + 1);
    expect(state().camera).toEqual(vec3(1, -4, 2));
  });

  it.each([
    ['φ', () => setPhi(degToRad(12))],
    ['θ', () => setTheta(degToRad(-30))],
    ['an axis', () => setAxis('n', vec3(1, 2, 3))],
    ['playback', () => setPlaying('phi', true)],
    ['the frame already shown', () => setFrame('world')],
  ])('moving %s does not, and keeps the orbit', (_, act) => {
    const before = state().reframe;
    act();
    expect(state().reframe).toBe(before);
    expect(state().camera).toEqual(ORBIT);
  });

  it('a locked figure refuses a preset and keeps its view, but Reset view still frames it', () => {
    applyChoices({ ...defaultChoices('en'), chapter: 'left', locked: true, camera: ORBIT });
    const before = state().reframe;
    patchChoices(PRESETS[0]?.choices ?? {});
    setFrame('q');
    expect(state().reframe).toBe(before);
    expect(state().camera).toEqual(ORBIT);
    requestFraming();
    expect(state().camera).toBeNull();
  });
});
