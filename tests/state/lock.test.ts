import { beforeEach, describe, expect, it } from 'vitest';
import { setAlgebra } from '../../src/chapters/algebra/state';
import { setComplex, setComplexView } from '../../src/chapters/complex/state';
import { setExampleAngle } from '../../src/chapters/example/state';
import { goToStep } from '../../src/chapters/frames/model';
import { setConjStep } from '../../src/chapters/rotation/state';
import { setNegate } from '../../src/chapters/unit/state';
import { degToRad, vec3 } from '../../src/quaternion';
import { advancePlayhead } from '../../src/state/playhead';
import { defineSlice } from '../../src/state/slices';
import {
  applyChoices,
  type Choices,
  choicesOf,
  commitPlayhead,
  defaultChoices,
  patchChoices,
  resetChoices,
  setAngle,
  setAxis,
  setCamera,
  setFrame,
  setPalette,
  setPhi,
  setPlaying,
  setSequence,
  setSpeed,
  setTheta,
  setToggle,
  stepAngle,
  useStore,
} from '../../src/state/store';

/** A slice of the state as any chapter defines one (not installed: its patch is what is tested). */
const probe = defineSlice('lockprobe', { defaults: { k: 0 }, params: [] });

/** Every action a control can take that changes a parameter (a choice the link carries). */
const PARAMETER_ACTIONS: readonly [string, () => unknown][] = [
  ['setPhi', () => setPhi(degToRad(10))],
  ['setTheta', () => setTheta(degToRad(-10))],
  ['setAngle', () => setAngle('theta', 1)],
  ['stepAngle (arrow keys)', () => stepAngle('phi', degToRad(1))],
  ['setAxis (sliders, typed, the knob)', () => setAxis('n', vec3(1, 2, 3))],
  ['setSpeed', () => setSpeed(2)],
  ['setToggle', () => setToggle('axes', false)],
  ['setFrame', () => setFrame('p')],
  ['patchChoices (presets, the worked example)', () => patchChoices({ phi: 1, theta: 2 })],
  ['resetChoices', () => resetChoices()],
  ['setSequence (add to the lecture)', () => setSequence(['v=1&ch=left'])],
  ['a slice’s patch', () => probe.patch({ k: 3 })],
  ['Special frames: Step forward', () => goToStep(1)],
  ['algebra: a cell of the table', () => setAlgebra({ row: 'k', column: 'j' })],
  ['algebra: the view', () => setAlgebra({ view: 'basis', turn: 0.5 })],
  ['complex: a point', () => setComplex('z1', { re: 0.5, im: 0.5 })],
  ['complex: the zoom', () => setComplexView({ zoom: 3 })],
  ['rotation: the step', () => setConjStep(2)],
  ['unit: −q', () => setNegate(true)],
  ['worked example: the angle', () => setExampleAngle('meant')],
];

const LOCKED: Choices = {
  ...defaultChoices('en'),
  chapter: 'left',
  phi: degToRad(40),
  speed: 1,
  embed: true,
  locked: true,
};

/** The choices, without what lock leaves free: the camera and playback (what plays, and φ, θ). */
function parameters(c: Choices) {
  const { camera: _camera, playing: _playing, phi: _phi, theta: _theta, ...rest } = choicesOf(c);
  return rest;
}

beforeEach(() => applyChoices(LOCKED));

describe('lock=1', () => {
  it.each(PARAMETER_ACTIONS)('refuses %s and changes nothing', (_name, act) => {
    const before = choicesOf(useStore.getState());
    act();
    expect(choicesOf(useStore.getState())).toEqual(before);
  });

  it('refuses the axis as it refuses a zero axis: the action says it was not applied', () => {
    expect(setAxis('m', vec3(0, 1, 0))).toBe(false);
  });

  it('leaves playback free: play, pause, and the angle where playback got to', () => {
    setPlaying('phi', true);
    expect(useStore.getState().playing.phi).toBe(true);
    for (let i = 0; i < 5; i++) advancePlayhead(0.1);
    setPlaying('phi', false);
    const s = useStore.getState();
    expect(s.playing.phi).toBe(false);
    expect(s.phi).toBeCloseTo(degToRad(40) + 0.5, 12);
    commitPlayhead();
    expect(parameters(useStore.getState())).toEqual(parameters(LOCKED));
  });

  it('leaves the palette free, as the language: it is how the reader sees, not what is shown', () => {
    setPalette('cb');
    expect(useStore.getState().palette).toBe('cb');
  });

  it('leaves the camera free', () => {
    setCamera(vec3(3, -4, 2));
    expect(useStore.getState().camera).toEqual(vec3(3, -4, 2));
  });

  // Without this, a refusal above could be an action that never changes anything.
  it.each(PARAMETER_ACTIONS)('applies %s once unlocked', (_name, act) => {
    applyChoices({ ...LOCKED, locked: false });
    const before = choicesOf(useStore.getState());
    act();
    expect(choicesOf(useStore.getState())).not.toEqual(before);
  });
});
