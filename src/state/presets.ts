/** Ready-made states of q and p, including every degenerate case worth seeing. */
import type { MessageKey } from '../i18n';
import { degToRad, normalizeVec3, scale, vec3 } from '../quaternion';
import type { Choices } from './store';

export interface Preset {
  readonly id: string;
  readonly label: MessageKey;
  readonly choices: Partial<Choices>;
}

const WORKED_N = normalizeVec3(vec3(-1, 1, 1));
const SKEW = normalizeVec3(vec3(0.3, -0.4, 1));

export const PRESETS: readonly Preset[] = [
  {
    id: 'example',
    label: 'preset.example',
    choices: {
      n: WORKED_N,
      phi: degToRad(70),
      m: normalizeVec3(vec3(1, 2, 3)),
      theta: degToRad(90),
    },
  },
  {
    id: 'ij',
    label: 'preset.ij',
    choices: { n: vec3(1, 0, 0), phi: degToRad(45), m: vec3(0, 1, 0), theta: degToRad(90) },
  },
  {
    id: 'parallel',
    label: 'preset.parallel',
    choices: { n: SKEW, phi: degToRad(40), m: SKEW, theta: degToRad(60) },
  },
  {
    id: 'antiparallel',
    label: 'preset.antiparallel',
    choices: { n: SKEW, phi: degToRad(40), m: scale(SKEW, -1), theta: degToRad(60) },
  },
  {
    id: 'perpendicular',
    label: 'preset.perpendicular',
    choices: { n: vec3(0, 0, 1), phi: degToRad(40), m: vec3(1, 0, 0), theta: degToRad(60) },
  },
  { id: 'qOne', label: 'preset.qOne', choices: { phi: 0 } },
  { id: 'pMinusOne', label: 'preset.pMinusOne', choices: { theta: Math.PI } },
];
