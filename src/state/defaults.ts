/** The starting state of the explorer. */
import { degToRad, fromPolarComplex, normalizeVec3, vec3 } from '../quaternion';

export const DEFAULT_N = normalizeVec3(vec3(0.25, -0.35, 1));
export const DEFAULT_PHI = degToRad(40);
export const DEFAULT_M = normalizeVec3(vec3(1, 0.35, 0.45));
export const DEFAULT_THETA = degToRad(65);
/** Playback speed of an angle, radians per second (30° a second: one turn in 12 s). */
export const DEFAULT_SPEED = degToRad(30);
export const MIN_SPEED = degToRad(1);
export const MAX_SPEED = degToRad(360);
/** Complex-numbers chapter: z₁ = 1.2 e^{i·30°}, z₂ = 0.9 e^{i·65°}. */
export const DEFAULT_Z1 = fromPolarComplex(1.2, degToRad(30));
export const DEFAULT_Z2 = fromPolarComplex(0.9, degToRad(65));
