/**
 * What the 2+2 planes chapter shows, as pure functions of the derived geometry and the store:
 * q, p and qp in the chosen frame, split into their (w, z) and (x, y) parts (6.7), and how far
 * each plane of qp has turned from p's.
 */
import {
  absComplex,
  type Complex,
  type Derived,
  inFrame,
  type PlaneTurn,
  partAngle,
  planeTurn,
  type Quat,
  splitTwoPlusTwo,
} from '../../quaternion';
import { chosenFrame } from '../../scene/framePick';
import type { AppState } from '../../state/store';

export type PlaneId = 'wz' | 'xy';
export const PLANE_IDS: readonly PlaneId[] = ['wz', 'xy'];

/** One quaternion's part in one plane, with its polar form (angle null when the part is 0). */
export interface PlanePart {
  readonly value: Complex;
  readonly radius: number;
  readonly angle: number | null;
}

/** Everything the panels and readouts show, in the chosen frame. */
export interface PlanesView {
  /** The rotation of the chosen frame (the identity for the world). */
  readonly rotation: Quat;
  readonly q: Quat;
  readonly p: Quat;
  readonly qp: Quat;
  readonly parts: {
    readonly [P in PlaneId]: {
      readonly q: PlanePart;
      readonly p: PlanePart;
      readonly qp: PlanePart;
    };
  };
  /** arg(qp) − arg(p) in each plane: φ in both, in the q-frame (6.18). */
  readonly turn: PlaneTurn;
}

function partOf(value: Complex): PlanePart {
  const radius = absComplex(value);
  return { value, radius, angle: partAngle(value) };
}

/** q, p and qp in the chosen frame, with their 2+2 parts and the turn of each plane. */
export function planesView(d: Derived, s: AppState): PlanesView {
  const rotation = chosenFrame(d, s);
  const { q, p, qp } = inFrame(d, rotation);
  const sq = splitTwoPlusTwo(q);
  const sp = splitTwoPlusTwo(p);
  const sqp = splitTwoPlusTwo(qp);
  const parts = {
    wz: { q: partOf(sq.wz), p: partOf(sp.wz), qp: partOf(sqp.wz) },
    xy: { q: partOf(sq.xy), p: partOf(sp.xy), qp: partOf(sqp.xy) },
  };
  return { rotation, q, p, qp, parts, turn: planeTurn(p, qp) };
}

/** True when a plane turned by φ, modulo a full turn (to 1e−9 rad); a null turn is not a turn. */
export function turnedByPhi(turn: number | null, phi: number): boolean {
  if (turn === null) return false;
  const d = Math.abs(turn - phi) % (2 * Math.PI);
  return Math.min(d, 2 * Math.PI - d) < 1e-9;
}
