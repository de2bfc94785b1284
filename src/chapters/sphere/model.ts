/**
 * What the 3-sphere chapter shows (DESIGN.md, item 11), as pure functions of the derived
 * geometry and the chapter's choices: q, p and qp projected from −1, the Hopf fibre of p (its
 * left orbit, on which qp runs as φ plays), q's own great circle (the line along n), and a field
 * of fibres through a circle of starting points, with the linking number of two of them. Every
 * number comes from the core (quaternion/sphere3.ts); this file only chooses and clips.
 */
import {
  cross,
  type Derived,
  dot,
  type FibreSide,
  fibrePoint,
  length,
  linkingNumber,
  type ProjectedFibre,
  projectedFibre,
  type Quat,
  sampleFibre,
  stereographic,
  type Vec3,
  vec3,
} from '../../quaternion';
import { CLIP_RADIUS, clippedRun, FADE_RADIUS } from '../../scene/stereographicView';
import { MAX_FIELD } from './state';

export { MAX_FIELD };

/** Samples of one whole fibre. */
export const FIBRE_SAMPLES = 180;
/** Samples of each fibre in the Gauss integral (enough for an integer to within ~0.02). */
const LINK_SAMPLES = 96;
/** When |n × m| is below this, n ∥ m and the starting points all lie on one fibre. */
const PARALLEL = 1e-6;

/** A fibre as the scene draws it: its exact shape and its clipped samples (xyz triplets). */
export interface DrawnFibre {
  readonly start: Quat;
  readonly shape: ProjectedFibre;
  /** The points within FADE_RADIUS, then those within CLIP_RADIUS, each one contiguous run. */
  readonly bright: Float32Array;
  readonly faint: Float32Array;
}

export interface FieldView {
  readonly side: FibreSide;
  /** The fibres through p (cos s + n sin s) (left) or (cos s + n sin s) p (right), s = jπ/N. */
  readonly fibres: readonly DrawnFibre[];
  /** vec p ∥ n: every starting point lies on p's own fibre, so the field is one circle. */
  readonly collapsed: boolean;
}

export interface SphereView {
  /** σ(q) = tan(φ/2) n, σ(p), σ(qp): null for a point at −1 (at infinity). */
  readonly q: Vec3 | null;
  readonly p: Vec3 | null;
  readonly qp: Vec3 | null;
  /** tan(φ/2): where q sits on its line along n; null at q = −1. */
  readonly qAlongN: number | null;
  /** p's left fibre about n: qp runs on it as φ plays. */
  readonly orbit: DrawnFibre;
}

/** p's fibre of `side` about n, with its shape and its clipped samples. */
export function drawnFibre(side: FibreSide, n: Vec3, start: Quat): DrawnFibre {
  const samples = sampleFibre(side, n, start, FIBRE_SAMPLES);
  return {
    start,
    shape: projectedFibre(side, n, start),
    bright: clippedRun(samples, FADE_RADIUS),
    faint: clippedRun(samples, CLIP_RADIUS),
  };
}

/**
 * The starting points of the field: p moved round its fibre of the other side, by s = jπ/count
 * (a half turn is enough: s and s + π give x and −x, which lie on one fibre). Their Hopf images
 * x̄ n x (left) or x n x̄ (right) then run round a circle about n, so their fibres fill a torus of
 * revolution about q's line, and are congruent Villarceau circles of it.
 */
export function fieldStarts(side: FibreSide, n: Vec3, p: Quat, count: number): Quat[] {
  const other: FibreSide = side === 'left' ? 'right' : 'left';
  return Array.from({ length: count }, (_, j) => fibrePoint(other, n, p, (Math.PI * j) / count));
}

/**
 * Whether vec p ∥ n (m ∥ n, or p = ±1): then p commutes with cos s + n sin s, its left and
 * right fibres are one circle, and every starting point lies on it.
 */
export function fieldCollapses(n: Vec3, p: Quat): boolean {
  return length(cross(n, vec3(p.x, p.y, p.z))) < PARALLEL;
}

/** The Gauss linking integral of two fibres, or null when either passes through −1. */
export function fibreLinking(side: FibreSide, n: Vec3, a: Quat, b: Quat): number | null {
  if (projectedFibre(side, n, a).kind === 'line' || projectedFibre(side, n, b).kind === 'line')
    return null;
  const sa = sampleFibre(side, n, a, LINK_SAMPLES);
  const sb = sampleFibre(side, n, b, LINK_SAMPLES);
  if (sa.includes(null) || sb.includes(null)) return null;
  return linkingNumber(sa as Vec3[], sb as Vec3[]);
}

/** The field depends on n, p, the side and the count, not on φ: kept while φ plays. */
let lastField: { key: string; view: FieldView } | null = null;

/** The field of `count` fibres of `side` about n through the starting points of fieldStarts. */
export function fieldView(d: Derived, side: FibreSide, count: number): FieldView {
  const { n, p } = d;
  const key = [n.x, n.y, n.z, p.w, p.x, p.y, p.z, side, count].join(' ');
  if (lastField?.key === key) return lastField.view;
  const collapsed = fieldCollapses(n, p);
  const starts = count === 0 ? [] : fieldStarts(side, n, p, collapsed ? 1 : count);
  const fibres = starts.map((start) => drawnFibre(side, n, start));
  const view: FieldView = { side, fibres, collapsed };
  lastField = { key, view };
  return view;
}

let lastLinking: { field: FieldView; linking: number | null } | null = null;

/**
 * The Gauss linking integral of the field's first two fibres (null when there are fewer, or
 * either is a line): for the readouts only, at their calm rate, never in the render loop.
 */
export function fieldLinking(d: Derived, field: FieldView): number | null {
  if (lastLinking?.field === field) return lastLinking.linking;
  const [a, b] = field.fibres;
  const linking = a && b ? fibreLinking(field.side, d.n, a.start, b.start) : null;
  lastLinking = { field, linking };
  return linking;
}

const cache = new WeakMap<Derived, SphereView>();
let lastOrbit: { key: string; orbit: DrawnFibre } | null = null;

/** The chapter's points and p's fibre for the derived geometry `d` (memoised per Derived). */
export function sphereView(d: Derived): SphereView {
  const cached = cache.get(d);
  if (cached) return cached;
  const key = [d.n.x, d.n.y, d.n.z, d.p.w, d.p.x, d.p.y, d.p.z].join(' ');
  if (lastOrbit?.key !== key) lastOrbit = { key, orbit: drawnFibre('left', d.n, d.p) };
  const q = stereographic(d.q);
  const view: SphereView = {
    q,
    p: stereographic(d.p),
    qp: stereographic(d.qp),
    qAlongN: q === null ? null : dot(q, d.n),
    orbit: lastOrbit.orbit,
  };
  cache.set(d, view);
  return view;
}

/** The rounded linking number, as the readouts say it: "+1", "−1" (null stays null). */
export function linkingText(linking: number | null): string | null {
  if (linking === null) return null;
  const k = Math.round(linking);
  return k > 0 ? `+${k}` : k < 0 ? `\u2212${-k}` : '0';
}
