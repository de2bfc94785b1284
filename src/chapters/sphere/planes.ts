/**
 * The same turn in the 2+2 planes (DESIGN.md, items 6 and 11): in q's special frame (n along
 * +z), left multiplication by q turns the (w, z) plane and the (x, y) plane both by φ; right
 * multiplication turns (w, z) by φ and (x, y) by −φ, which is why its fibres link the other way.
 */
import {
  absComplex,
  type Complex,
  type Derived,
  type FibreSide,
  inFrame,
  leftActionPlaneTraceInto,
  mul,
  PLANE_SAMPLE_STRIDE,
  type PlaneTurn,
  partAngle,
  planeTurn,
  rightActionPlaneTraceInto,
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
  /** Which product is shown: qp (left) or pq (right). */
  readonly side: FibreSide;
  /** q, p and the product (qp on the left side, pq on the right) in each plane. */
  readonly parts: { readonly [P in PlaneId]: { q: PlanePart; p: PlanePart; qp: PlanePart } };
  /**
   * arg(product) − arg(p) in each plane, wrapped, null where p has no part there: φ in both for
   * qp; φ in (w, z) and −φ in (x, y) for pq.
   */
  readonly turn: PlaneTurn;
}

function partOf(value: Complex): PlanePart {
  return { value, radius: absComplex(value), angle: partAngle(value) };
}

/** q, p and qp (left) or pq (right) in q's frame, split into their (w, z) and (x, y) parts. */
export function spherePlanes(d: Derived, side: FibreSide = 'left'): SpherePlanes {
  const product = side === 'left' ? d.qp : mul(d.p, d.q);
  const { q, p, qp } = inFrame({ q: d.q, p: d.p, qp: product }, d.qFrame.rotation);
  const [sq, sp, sqp] = [q, p, qp].map(splitTwoPlusTwo) as [
    ReturnType<typeof splitTwoPlusTwo>,
    ReturnType<typeof splitTwoPlusTwo>,
    ReturnType<typeof splitTwoPlusTwo>,
  ];
  return {
    side,
    parts: {
      wz: { q: partOf(sq.wz), p: partOf(sp.wz), qp: partOf(sqp.wz) },
      xy: { q: partOf(sq.xy), p: partOf(sp.xy), qp: partOf(sqp.xy) },
    },
    turn: planeTurn(p, qp),
  };
}

/** The product's whole path in both planes as φ runs from −π to π, into `out` (w, z, x, y). */
export function planePathInto(
  out: Float64Array,
  d: Derived,
  side: FibreSide = 'left',
): Float64Array {
  const trace = side === 'left' ? leftActionPlaneTraceInto : rightActionPlaneTraceInto;
  return trace(out, d.n, d.p, d.qFrame.rotation, -Math.PI, Math.PI, PLANE_PATH_SAMPLES);
}

export const PLANE_PATH_LENGTH = PLANE_SAMPLE_STRIDE * PLANE_PATH_SAMPLES;
