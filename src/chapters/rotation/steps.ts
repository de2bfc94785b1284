/**
 * The two steps of q p q⁻¹ on the 2+2 planes (6.7), (6.25)–(6.26), from the derived products
 * only: p, p q⁻¹ and q (p q⁻¹) turned into q's special frame (n along +z), split into their
 * (w, z) and (x, y) parts, and how far each step turned each plane. In that frame step 1 turns
 * (w, z) by −φ and (x, y) by +φ; step 2 turns (w, z) back by +φ and (x, y) by another +φ.
 * The passive sandwich q⁻¹ p q goes p → q⁻¹ p → (q⁻¹ p) q: (w, z) by −φ and back by +φ, (x, y)
 * by −φ twice.
 */
import {
  absComplex,
  type Complex,
  type Derived,
  partAngle,
  planeTurn,
  type RotationSense,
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

/**
 * One plane of a sandwich made in two steps, p → mid → end: active p → p q⁻¹ → q (p q⁻¹),
 * passive p → q⁻¹ p → (q⁻¹ p) q.
 */
export interface SandwichPlane {
  readonly p: StepPart;
  readonly mid: StepPart;
  readonly end: StepPart;
  /**
   * arg(mid) − arg(p), in (−π, π]; null when a part is 0. Active: −φ in (w, z), +φ in (x, y);
   * passive: −φ in both.
   */
  readonly one: number | null;
  /** arg(end) − arg(mid), in (−π, π]: active +φ in both; passive +φ in (w, z), −φ in (x, y). */
  readonly two: number | null;
  /** The end is back on p in this plane (always so in (w, z)), to 1e−9. */
  readonly backOnP: boolean;
}

export type SandwichPlanes = { readonly [P in StepPlaneId]: SandwichPlane };

/** One plane of the active steps, named by its products. */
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

const caches: { readonly [S in RotationSense]: WeakMap<Derived, SandwichPlanes> } = {
  active: new WeakMap(),
  passive: new WeakMap(),
};

/** The two steps of the sandwich in `sense` on the planes of q's special frame. */
export function sandwichPlanes(d: Derived, sense: RotationSense): SandwichPlanes {
  const cache = caches[sense];
  const cached = cache.get(d);
  if (cached) return cached;
  const frame = d.qFrame.rotation;
  const [midQuat, endQuat] = sense === 'active' ? [d.pqInv, d.qpqInv] : [d.qInvP, d.qInvPq];
  const p = turnQuat(frame, d.p);
  const mid = turnQuat(frame, midQuat);
  const end = turnQuat(frame, endQuat);
  const one = planeTurn(p, mid);
  const two = planeTurn(mid, end);
  const sp = splitTwoPlusTwo(p);
  const sm = splitTwoPlusTwo(mid);
  const se = splitTwoPlusTwo(end);
  const plane = (id: StepPlaneId): SandwichPlane => ({
    p: partOf(sp[id]),
    mid: partOf(sm[id]),
    end: partOf(se[id]),
    one: one[id],
    two: two[id],
    backOnP: Math.hypot(se[id].re - sp[id].re, se[id].im - sp[id].im) < SAME_POINT,
  });
  const view = { wz: plane('wz'), xy: plane('xy') };
  cache.set(d, view);
  return view;
}

/** The active steps p → p q⁻¹ → q (p q⁻¹) on the planes of q's special frame. */
export function twoStepPlanes(d: Derived): TwoStepPlanes {
  const planes = sandwichPlanes(d, 'active');
  const named = ({ mid, end, ...rest }: SandwichPlane): StepPlane => ({
    ...rest,
    pqInv: mid,
    qpqInv: end,
  });
  return { wz: named(planes.wz), xy: named(planes.xy) };
}
