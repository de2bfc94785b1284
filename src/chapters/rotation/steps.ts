/**
 * The two steps of q p q⁻¹ on the 2+2 planes (6.7), (6.25)–(6.26), from the derived products
 * only: p, p q⁻¹ and q (p q⁻¹) turned into q's special frame (n along +z), split into their
 * (w, z) and (x, y) parts, and how far each step turned each plane. In that frame step 1 turns
 * (w, z) by −φ and (x, y) by +φ; step 2 turns (w, z) back by +φ and (x, y) by another +φ.
 */
import {
  absComplex,
  type Complex,
  type Derived,
  partAngle,
  planeTurn,
  splitTwoPlusTwo,
  turnQuat,
} from '../../quaternion';

export type StepPlaneId = 'wz' | 'xy';
export const STEP_PLANE_IDS: readonly StepPlaneId[] = ['wz', 'xy'];

/** One quaternion's part in one plane, with its polar form (angle null when the part is 0). */
export interface StepPart {
  readonly value: Complex;
  readonly radius: number;
  readonly angle: number | null;
}

/** One plane of the two steps. */
export interface StepPlane {
  readonly p: StepPart;
  readonly pqInv: StepPart;
  readonly qpqInv: StepPart;
  /** arg(p q⁻¹) − arg(p), in (−π, π]: −φ in (w, z), +φ in (x, y); null when a part is 0. */
  readonly one: number | null;
  /** arg(q p q⁻¹) − arg(p q⁻¹), in (−π, π]: +φ in both; null when a part is 0. */
  readonly two: number | null;
  /** q p q⁻¹ is back on p in this plane (always so in (w, z)), to 1e−9. */
  readonly backOnP: boolean;
}

export type TwoStepPlanes = { readonly [P in StepPlaneId]: StepPlane };

/** Closer than this, two points of a plane count as one (they share a label). */
const SAME_POINT = 1e-9;

function partOf(value: Complex): StepPart {
  return { value, radius: absComplex(value), angle: partAngle(value) };
}

const cache = new WeakMap<Derived, TwoStepPlanes>();

/** The two steps on the planes of q's special frame, for the derived geometry `d`. */
export function twoStepPlanes(d: Derived): TwoStepPlanes {
  const cached = cache.get(d);
  if (cached) return cached;
  const frame = d.qFrame.rotation;
  const p = turnQuat(frame, d.p);
  const pqInv = turnQuat(frame, d.pqInv);
  const qpqInv = turnQuat(frame, d.qpqInv);
  const one = planeTurn(p, pqInv);
  const two = planeTurn(pqInv, qpqInv);
  const sp = splitTwoPlusTwo(p);
  const sh = splitTwoPlusTwo(pqInv);
  const sr = splitTwoPlusTwo(qpqInv);
  const plane = (id: StepPlaneId): StepPlane => ({
    p: partOf(sp[id]),
    pqInv: partOf(sh[id]),
    qpqInv: partOf(sr[id]),
    one: one[id],
    two: two[id],
    backOnP: Math.hypot(sr[id].re - sp[id].re, sr[id].im - sp[id].im) < SAME_POINT,
  });
  const view = { wz: plane('wz'), xy: plane('xy') };
  cache.set(d, view);
  return view;
}
