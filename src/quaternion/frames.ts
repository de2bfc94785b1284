/**
 * The special frames of §6: turn the whole space so that q lies along +z and p has no
 * x-component. Conjugating both factors by one rotation R keeps their scalar parts and
 * turns the vector part of the product by R too (6.13–6.15), so nothing is lost.
 */
import { fromAxisAngle } from './polar';
import { IDENTITY, mul, type Quat } from './quat';
import { rotate } from './rotation';
import { length, vec3, X_AXIS, Y_AXIS, Z_AXIS } from './vec3';

/** Below this fraction of its length, a component counts as zero: the step is then free. */
const DEGENERATE = 1e-12;

/** One of the article's three turns. */
export interface FrameStep {
  readonly about: 'y' | 'x' | 'z';
  /** Turning angle in radians, right-hand rule about the named axis. */
  readonly angle: number;
  /** The unit quaternion of this turn alone. */
  readonly rotation: Quat;
}

/** The result of `specialFrame(q, p)`. */
export interface SpecialFrame {
  /** R = R_z R_x R_y: the three turns, the one about y first. */
  readonly rotation: Quat;
  /** R q R⁻¹: x = y = 0 and z ≥ 0, scalar part unchanged (6.16). */
  readonly q: Quat;
  /** R p R⁻¹: x = 0 and y ≥ 0, scalar part unchanged (6.17). */
  readonly p: Quat;
  /** The turns in the order they are made: about y, about x, about z. */
  readonly steps: readonly [FrameStep, FrameStep, FrameStep];
  /** vec q = 0 (q = ±1): any axis is q's axis; the first two turns are then the identity. */
  readonly qAxisUndefined: boolean;
  /** vec p is along q's axis (or zero): the third turn is free and is the identity. */
  readonly pOnAxis: boolean;
}

/**
 * R q R⁻¹ for a unit R: q seen in the frame turned by R. The scalar part is kept and the vector
 * part turned (6.13–6.15), so products commute with it: turn(R, ab) = turn(R, a) turn(R, b).
 */
export function turnQuat(r: Quat, q: Quat): Quat {
  const v = rotate(r, q);
  return { w: q.w, x: v.x, y: v.y, z: v.z };
}

const conjugateBy = turnQuat;

function step(about: 'y' | 'x' | 'z', angle: number): FrameStep {
  const axis = about === 'y' ? Y_AXIS : about === 'x' ? X_AXIS : Z_AXIS;
  return { about, angle, rotation: fromAxisAngle(axis, angle) };
}

/**
 * The special frame of the pair (q, p), §6: (a) turn about y until q's x-component is 0,
 * (b) turn about x until q's y-component is 0, with z ≥ 0, so q lies along +z; (c) turn about z
 * until p's x-component is 0, with y ≥ 0. Any quaternions are accepted; only the vector parts
 * are turned. For the p-frame of the reciprocity picture call `specialFrame(p, q)`.
 *
 * Degenerate cases, chosen to be stable: when vec q = 0 the first two turns are the identity;
 * when vec q lies along y, turn (a) is the identity; when vec p is along q's axis, turn (c)
 * is the identity. A component counts as zero below 1e−12 of its vector's length.
 */
export function specialFrame(q: Quat, p: Quat): SpecialFrame {
  const qLen = length(vec3(q.x, q.y, q.z));
  const qAxisUndefined = !(qLen > 0);
  // (a) The rotation about y by a maps (x, z) to (x cos a + z sin a, −x sin a + z cos a).
  //     With x = r sin β, z = r cos β, a = −β leaves x = 0 and z = r ≥ 0.
  const xz = Math.hypot(q.x, q.z);
  const a = qAxisUndefined || xz <= DEGENERATE * qLen ? 0 : -Math.atan2(q.x, q.z);
  const stepY = step('y', a);
  const q1 = conjugateBy(stepY.rotation, q);
  // (b) The rotation about x by b maps (y, z) to (y cos b − z sin b, y sin b + z cos b).
  //     With y = ρ sin γ, z = ρ cos γ, b = γ leaves y = 0 and z = ρ ≥ 0.
  const b = qAxisUndefined ? 0 : Math.atan2(q1.y, q1.z);
  const stepX = step('x', b);
  const ryx = mul(stepX.rotation, stepY.rotation);
  const pAfterTwo = conjugateBy(ryx, p);
  // (c) The rotation about z by c maps (x, y) to (x cos c − y sin c, x sin c + y cos c).
  //     With x = ρ sin δ, y = ρ cos δ, c = δ leaves x = 0 and y = ρ ≥ 0.
  const pLen = length(vec3(p.x, p.y, p.z));
  const pxy = Math.hypot(pAfterTwo.x, pAfterTwo.y);
  const pOnAxis = !(pxy > DEGENERATE * pLen);
  const c = pOnAxis ? 0 : Math.atan2(pAfterTwo.x, pAfterTwo.y);
  const stepZ = step('z', c);
  const rotation = mul(stepZ.rotation, ryx);
  const qTurned = conjugateBy(rotation, q);
  const pTurned = conjugateBy(rotation, p);
  return {
    rotation,
    // The constraints hold to rounding; write the zeros exactly so tables show 0, not 1e−17.
    q: { w: q.w, x: 0, y: 0, z: qAxisUndefined ? 0 : Math.abs(qTurned.z) },
    p: { w: p.w, x: 0, y: pOnAxis ? 0 : Math.abs(pTurned.y), z: pTurned.z },
    steps: [stepY, stepX, stepZ],
    qAxisUndefined,
    pOnAxis,
  };
}

/** The identity frame, for the "world" view. */
export const WORLD_FRAME: Quat = IDENTITY;
