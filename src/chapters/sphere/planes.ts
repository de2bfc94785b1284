/**
 * The same turn in the 2+2 planes (DESIGN.md, items 6 and 11): in q's special frame (n along
 * +z), left multiplication by q turns the (w, z) plane and the (x, y) plane both by φ.
 */
import {
  absComplex,
  type Complex,
  type Derived,
  inFrame,
  leftActionPlaneTraceInto,
  PLANE_SAMPLE_STRIDE,
  type PlaneTurn,
  partAngle,
  planeTurn,
  splitTwoPlusTwo,
} from '../../quaternion';

export type PlaneId = 'wz' | 'xy';
export const PLANE_IDS: readonly PlaneId[] = ['wz', 'xy'];
/** Samples of qp's whole circle in each plane as φ runs once round. */
export const PLANE_PATH_SAMPLES = 129;

export interface PlanePart {
  readonly value: Complex;
  readonly radius: number;
  readonly angle: number | null;
}

export interface SpherePlanes {
  readonly parts: { readonly [P in PlaneId]: { q: PlanePart; p: PlanePart; qp: PlanePart } };
  /** arg(qp) − arg(p) in each plane: φ in both (wrapped), null where p has no part there. */
  readonly turn: PlaneTurn;
}

function partOf(value: Complex): PlanePart {
  return { value, radius: absComplex(value), angle: partAngle(value) };
}

/** q, p and qp in q's frame, split into their (w, z) and (x, y) parts. */
export function spherePlanes(d: Derived): SpherePlanes {
  const { q, p, qp } = inFrame(d, d.qFrame.rotation);
  const [sq, sp, sqp] = [q, p, qp].map(splitTwoPlusTwo) as [
    ReturnType<typeof splitTwoPlusTwo>,
    ReturnType<typeof splitTwoPlusTwo>,
    ReturnType<typeof splitTwoPlusTwo>,
  ];
  return {
    parts: {
      wz: { q: partOf(sq.wz), p: partOf(sp.wz), qp: partOf(sqp.wz) },
      xy: { q: partOf(sq.xy), p: partOf(sp.xy), qp: partOf(sqp.xy) },
    },
    turn: planeTurn(p, qp),
  };
}

/** qp's whole path in both planes as φ runs from −π to π, written into `out` (w, z, x, y). */
export function planePathInto(out: Float64Array, d: Derived): Float64Array {
  return leftActionPlaneTraceInto(
    out,
    d.n,
    d.p,
    d.qFrame.rotation,
    -Math.PI,
    Math.PI,
    PLANE_PATH_SAMPLES,
  );
}

export const PLANE_PATH_LENGTH = PLANE_SAMPLE_STRIDE * PLANE_PATH_SAMPLES;
