/**
 * The spherical triangle of DESIGN.md geometry 7: the directions of vec q, vec p and vec(qp) on
 * the unit sphere, and what becomes of each side when a corner has no direction.
 */
import { angleBetween, type Derived, length, type Vec3, vectorPart, ZERO3 } from '../../quaternion';

/** Shorter than this, a vector part has no direction (the arrows draw it as a dot, too). */
export const NO_DIRECTION = 1e-6;
/** Closer than this to 0 or π, two directions count as the same or as opposite. */
const PARALLEL = 1e-6;

export type Corner = 'q' | 'p' | 'qp';

/**
 * One side of the triangle: an arc; a single point (same direction); a half circle, one of
 * infinitely many (opposite directions); or nothing, when a corner has no direction.
 */
export interface TriangleSide {
  readonly from: Corner;
  readonly to: Corner;
  readonly kind: 'arc' | 'same' | 'opposite' | 'missing';
  /** The side's length on the unit sphere, radians; null when a corner is missing. */
  readonly angle: number | null;
}

export interface SphericalTriangle {
  /** The three vector parts; a vector shorter than NO_DIRECTION is replaced by ZERO3. */
  readonly corners: { readonly [C in Corner]: Vec3 };
  readonly missing: readonly Corner[];
  /** q–p, p–qp, qp–q. */
  readonly sides: readonly [TriangleSide, TriangleSide, TriangleSide];
}

function side(corners: SphericalTriangle['corners'], from: Corner, to: Corner): TriangleSide {
  const a = corners[from];
  const b = corners[to];
  if (length(a) === 0 || length(b) === 0) return { from, to, kind: 'missing', angle: null };
  const angle = angleBetween(a, b);
  const kind = angle < PARALLEL ? 'same' : angle > Math.PI - PARALLEL ? 'opposite' : 'arc';
  return { from, to, kind, angle };
}

/** The triangle of the current product, with its degenerate sides named. */
export function sphericalTriangle(d: Derived): SphericalTriangle {
  const direction = (v: Vec3) => (length(v) < NO_DIRECTION ? ZERO3 : v);
  const corners = {
    q: direction(vectorPart(d.q)),
    p: direction(vectorPart(d.p)),
    qp: direction(vectorPart(d.qp)),
  };
  const missing = (['q', 'p', 'qp'] as const).filter((c) => length(corners[c]) === 0);
  return {
    corners,
    missing,
    sides: [side(corners, 'q', 'p'), side(corners, 'p', 'qp'), side(corners, 'qp', 'q')],
  };
}

let lastDerived: Derived | undefined;
let lastTriangle: SphericalTriangle | undefined;

/** sphericalTriangle(d), computed once per derived state: the scene's three arcs share it. */
export function triangleOf(d: Derived): SphericalTriangle {
  if (d !== lastDerived || !lastTriangle) {
    lastDerived = d;
    lastTriangle = sphericalTriangle(d);
  }
  return lastTriangle;
}
