/** The starting state of the explorer. */
import { degToRad, normalizeVec3, vec3 } from '../quaternion';

export const DEFAULT_N = normalizeVec3(vec3(0.25, -0.35, 1));
export const DEFAULT_PHI = degToRad(40);
export const DEFAULT_M = normalizeVec3(vec3(1, 0.35, 0.45));
export const DEFAULT_THETA = degToRad(65);
/** Playback speed of an angle, radians per second (30° a second: one turn in 12 s). */
export const DEFAULT_SPEED = degToRad(30);
export const MIN_SPEED = degToRad(1);
export const MAX_SPEED = degToRad(360);
