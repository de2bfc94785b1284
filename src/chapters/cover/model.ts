/**
 * What the double-cover chapter shows, from the core only (DESIGN.md, item 12): the die turned
 * by q p q⁻¹, R(q) beside R(−q), q's place on its circle 1 → −1 → 1, the belt's cross-sections
 * turned by R(H(s, t)) and the loops of the ball of rotations.
 *
 * The belt homotopy H of the core turns the object about k, with the belt along i. The chapter
 * draws it about the chosen axis n: everything is turned by g = the rotation that takes k to n
 * (the inverse of q's special-frame turn), so H_n(s, t) = g H(s, t) g⁻¹ and the object's end,
 * H_n(1, t) = cos t + n sin t, is q itself when t = φ.
 */
import {
  beltHomotopy,
  conj,
  type Derived,
  type Matrix3,
  maxEntryDifference,
  mul,
  type Quat,
  rotate,
  rotationBallPoint,
  toMatrix3,
  turnQuat,
  type Vec3,
  vec3,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
} from '../../quaternion';
import { type BallPath, ballPath } from '../../scene/ballPath';
import { dieModel, type SolidModel, slabModel, turnSolid } from '../../scene/solidModel';
import type { CoverSlice } from './state';

const TWO_PI = 2 * Math.PI;
/** Below this, a difference counts as rounding: q = ±1, R = I, a loop that closes. */
export const COVER_TOLERANCE = 1e-9;

/** φ counted from 0 to 360° (the store keeps it in (−180°, 180°]). */
export function turnedPhi(phi: number): number {
  const t = phi < 0 ? phi + TWO_PI : phi;
  return t >= TWO_PI ? t - TWO_PI : t;
}

/**
 * The belt's time t for the quaternion angle φ: t = φ (0 to 360°, the object turns 720°), or,
 * with the object turning only 360°, t = φ/2 (0 to 180°) as φ goes once round.
 */
export function beltTime(phi: number, half: boolean): number {
  const t = turnedPhi(phi);
  return half ? t / 2 : t;
}

/** The longest belt time of the loop: 360° (720° of turning), or 180° (360° of turning). */
export function loopEnd(half: boolean): number {
  return half ? Math.PI : TWO_PI;
}

/** g: the turn that takes k to n (H's frame to the scene's). */
export function frameOfN(d: Derived): Quat {
  return conj(d.qFrame.rotation);
}

/** H_n(s, t) = g H(s, t) g⁻¹: the turn of the belt's cross-section at s, about the axis n. */
export function sectionTurn(g: Quat, s: number, t: number): Quat {
  return turnQuat(g, beltHomotopy(s, t));
}

function largestEntry(a: Matrix3, b: Matrix3): number {
  return maxEntryDifference(a, b);
}

const IDENTITY_MATRIX: Matrix3 = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

export interface CoverView {
  /** φ from 0 to 360°, and the rotation angle 2φ from 0 to 720°. */
  readonly phiTurned: number;
  readonly rotationAngle: number;
  readonly q: Quat;
  readonly negQ: Quat;
  /** The drawn matrix R(q), and R(−q) with the largest difference of their entries. */
  readonly matrix: Matrix3;
  readonly negMatrix: Matrix3;
  readonly matrixDifference: number;
  /** max |R(q) − I|: 0 when the die is back where it started. */
  readonly identityDifference: number;
  readonly qIsOne: boolean;
  readonly qIsMinusOne: boolean;
  /** The die is where it started (R(q) = I), whichever sign q has. */
  readonly backToStart: boolean;
  /** The belt's time t, the loop's end T, and the ball's cross-section s = 1 − shrink. */
  readonly t: number;
  readonly loopEnd: number;
  readonly s: number;
  /** The turn at s now, H_n(s, t), and its point of the ball of rotations. */
  readonly section: Quat;
  readonly ballPoint: Vec3;
  /** The rotation at the loop's end, H_n(s, T): the identity when the loop closes. */
  readonly loopEndTurn: Quat;
  readonly loopCloses: boolean;
  /** The object at the belt's end: H_n(1, t) (q itself while it turns 720°). */
  readonly object: Quat;
}

/** The chapter's numbers for the derived geometry, the live φ and the chapter's choices. */
export function coverView(d: Derived, phi: number, slice: CoverSlice): CoverView {
  const g = frameOfN(d);
  const matrix = toMatrix3(d.q);
  const negMatrix = toMatrix3(d.negQ);
  const identityDifference = largestEntry(matrix, IDENTITY_MATRIX);
  const phiTurned = turnedPhi(phi);
  const t = beltTime(phi, slice.half);
  const end = loopEnd(slice.half);
  const s = 1 - slice.shrink;
  const section = sectionTurn(g, s, t);
  const loopEndTurn = sectionTurn(g, s, end);
  return {
    phiTurned,
    rotationAngle: 2 * phiTurned,
    q: d.q,
    negQ: d.negQ,
    matrix,
    negMatrix,
    matrixDifference: largestEntry(matrix, negMatrix),
    identityDifference,
    qIsOne: 1 - d.q.w < COVER_TOLERANCE,
    qIsMinusOne: 1 + d.q.w < COVER_TOLERANCE,
    backToStart: identityDifference < COVER_TOLERANCE,
    t,
    loopEnd: end,
    s,
    section,
    ballPoint: rotationBallPoint(section),
    loopEndTurn,
    loopCloses: 1 - Math.abs(loopEndTurn.w) < COVER_TOLERANCE,
    object: sectionTurn(g, 1, t),
  };
}

/** Samples of a loop in the ball (one belt time each). */
const LOOP_SAMPLES = 240;
let loopCache: { key: string; path: BallPath } | null = null;

/**
 * The loop t ↦ H_n(s, t), t from 0 to T, in the ball of rotations: at s = 1 the object's own
 * path (two diameters for 720°, one for 360°), at s = 0 the identity. Kept for the last axis,
 * shrink and turn, so a playing angle does not recompute it.
 */
export function coverLoop(d: Derived, slice: CoverSlice): BallPath {
  const key = `${d.n.x},${d.n.y},${d.n.z},${slice.shrink},${slice.half}`;
  if (loopCache?.key === key) return loopCache.path;
  const g = frameOfN(d);
  const s = 1 - slice.shrink;
  const path = ballPath((t) => sectionTurn(g, s, t), 0, loopEnd(slice.half), LOOP_SAMPLES);
  loopCache = { key, path };
  return path;
}

/** The die of the chapter, half side 0.5, and a smaller one at the belt's end. */
export const DIE: SolidModel = dieModel(0.5);
export const BELT_DIE_HALF = 0.3;
export const BELT_DIE: SolidModel = dieModel(BELT_DIE_HALF);

/** The belt: from the wall at WALL_AT (in H's frame, along i) for BELT_LENGTH, BELT_WIDTH wide. */
export const WALL_AT = vec3(-0.75, 0, 0);
export const BELT_LENGTH = 1.6;
export const BELT_WIDTH = 0.42;
export const BELT_SECTIONS = 97;
export const WALL: SolidModel = slabModel(1.1, 0.06, [0.42, 0.45, 0.5]);

const add = (a: Vec3, b: Vec3, k = 1) => vec3(a.x + k * b.x, a.y + k * b.y, a.z + k * b.z);

/** The belt's centre line and frame in H's frame, for belt time t: sections 0…BELT_SECTIONS − 1. */
function beltFrame(t: number, visit: (k: number, centre: Vec3, turn: Quat) => void): Vec3 {
  let centre = WALL_AT;
  let tangent = X_AXIS;
  const ds = BELT_LENGTH / (BELT_SECTIONS - 1);
  for (let k = 0; k < BELT_SECTIONS; k++) {
    const turn = beltHomotopy(k / (BELT_SECTIONS - 1), t);
    const next = rotate(turn, X_AXIS);
    // The centre line follows the turned cross-sections: its tangent is R(H(s, t)) i.
    if (k > 0) centre = add(centre, add(tangent, next), ds / 2);
    tangent = next;
    visit(k, centre, turn);
  }
  return add(centre, tangent, BELT_DIE_HALF);
}

/**
 * Writes the belt for belt time t into the strip buffers (scene/StripMesh.tsx): section k at s =
 * k/(BELT_SECTIONS − 1), its width along R(H(s, t)) j and its normal R(H(s, t)) k, the whole
 * turned by g. Returns the number of sections.
 */
export function fillBelt(
  g: Quat,
  t: number,
  positions: Float32Array,
  normals: Float32Array,
): number {
  beltFrame(t, (k, centre, turn) => {
    const width = rotate(turn, Y_AXIS);
    const normal = rotate(g, rotate(turn, Z_AXIS));
    const left = rotate(g, add(centre, width, -BELT_WIDTH / 2));
    const right = rotate(g, add(centre, width, BELT_WIDTH / 2));
    const i = 6 * k;
    positions.set([left.x, left.y, left.z, right.x, right.y, right.z], i);
    normals.set([normal.x, normal.y, normal.z, normal.x, normal.y, normal.z], i);
  });
  return BELT_SECTIONS;
}

/**
 * The die at the belt's end: turned by H_n(1, t) after the scene's frame g (its vertices are
 * (H_n g) v (H_n g)⁻¹), centred where the belt ends.
 */
export function beltDiePose(g: Quat, t: number): { rotation: Quat; at: Vec3 } {
  const end = beltFrame(t, () => {});
  return { rotation: mul(sectionTurn(g, 1, t), g), at: rotate(g, end) };
}

/** The wall, turned into the scene's frame. */
export function wallPose(g: Quat): { rotation: Quat; at: Vec3 } {
  return { rotation: g, at: rotate(g, WALL_AT) };
}

/** The die's vertices turned by q into `positions` (with normals), centred at the origin. */
export function turnDie(q: Quat, positions: Float32Array, normals: Float32Array): void {
  turnSolid(DIE, q, vec3(0, 0, 0), positions, normals);
}
