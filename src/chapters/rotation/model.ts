/**
 * What the rotation chapter shows as numbers, from the derived geometry and core functions
 * only: each product's turn about n, its height along n and its scalar part, and the article's
 * computation in q's frame. Memoised per Derived object, so readouts and text share it.
 */
import {
  type CylinderShape,
  conjugationInFrame,
  type Derived,
  dot,
  type FrameConjugation,
  length,
  perpendicularTurn,
  type Quat,
  type RotationSense,
  rotate,
  turnQuat,
  type Vec3,
  vec3,
  vectorPart,
} from '../../quaternion';

/** The objects of the chapter, in the order the table lists them. */
export const ROW_IDS = ['p', 'pqInv', 'qpqInv', 'qInvP', 'qInvPq'] as const;
export type RowId = (typeof ROW_IDS)[number];

/** How many φ each product turns the perpendicular part of p by (DESIGN.md geometry 4). */
export const TURN_IN_PHI: { readonly [K in RowId]: number } = {
  p: 0,
  pqInv: 1,
  qpqInv: 2,
  qInvP: -1,
  qInvPq: -2,
};

export interface RotationRow {
  readonly id: RowId;
  readonly value: Quat;
  /** Turn of vec⊥n from that of p, in (−π, π]; undefined when vec p has no part ⊥ n. */
  readonly turn: number | undefined;
  /** The component along n: the height on the cylinder. */
  readonly along: number;
}

export interface RotationView {
  readonly rows: { readonly [K in RowId]: RotationRow };
  /** (6.25)–(6.29) in q's special frame. */
  readonly frame: FrameConjugation;
  /** q⁻¹ p q in the same frame: |p₀₃| e^{kθ₀₃} + j p₂ e^{k 2φ} (the passive sense). */
  readonly framePassive: Quat;
  /** vec p has (almost) no part perpendicular to n: the cone is a line and nothing moves. */
  readonly onAxis: boolean;
  /** vec p = 0 (p = ±1): nothing to rotate. */
  readonly pScalar: boolean;
  /** vec q = 0 (q = ±1): the rotation is by 0° or 360°. */
  readonly qScalar: boolean;
}

/** Below this, a length counts as zero for the notes about degenerate cases. */
const TINY = 1e-9;

const cache = new WeakMap<Derived, RotationView>();

/**
 * The chapter's numbers for the derived geometry `d` of quaternion angle `phi`. Precondition:
 * `phi` is the φ that `d` was derived from (the cache is keyed on `d`, which fixes φ).
 */
export function rotationView(d: Derived, phi: number): RotationView {
  const cached = cache.get(d);
  if (cached) return cached;
  const vp = vectorPart(d.p);
  const values: { readonly [K in RowId]: Quat } = {
    p: d.p,
    pqInv: d.pqInv,
    qpqInv: d.qpqInv,
    qInvP: d.qInvP,
    qInvPq: d.qInvPq,
  };
  const row = (id: RowId): RotationRow => {
    const v = vectorPart(values[id]);
    return { id, value: values[id], turn: perpendicularTurn(vp, v, d.n), along: dot(v, d.n) };
  };
  const view: RotationView = {
    rows: {
      p: row('p'),
      pqInv: row('pqInv'),
      qpqInv: row('qpqInv'),
      qInvP: row('qInvP'),
      qInvPq: row('qInvPq'),
    },
    frame: conjugationInFrame(d.qFrame.rotation, phi, d.p),
    framePassive: turnQuat(d.qFrame.rotation, d.qInvPq),
    onAxis: length(vp) >= TINY && d.cone.radius < TINY,
    pScalar: length(vp) < TINY,
    qScalar: length(vectorPart(d.q)) < TINY,
  };
  cache.set(d, view);
  return view;
}

/** Samples of a trace per full turn of the angle that draws it. */
export const SAMPLES_PER_TURN = 256;

/**
 * How many samples a trace needs when its drawing angle runs over `span` radians: in
 * proportion, at least 2, and 0 when the span is too short to draw. Callers clamp it to
 * their buffer's capacity.
 */
export function samplesFor(span: number): number {
  const size = Math.abs(span);
  if (!(size > 1e-9)) return 0;
  return Math.max(2, Math.ceil((size / (2 * Math.PI)) * SAMPLES_PER_TURN) + 1);
}

/** The two-step mode: 0 shows q p q⁻¹ at once, 1 the first step, 2 the second. */
export type ConjStep = 0 | 1 | 2;

/** The chapter's step as a step of the two (anything else counts as 0). */
export function asConjStep(value: number): ConjStep {
  return value === 1 || value === 2 ? value : 0;
}

/** Which arrows the current step shows. */
export function shownInStep(step: ConjStep): { readonly pqInv: boolean; readonly qpqInv: boolean } {
  return { pqInv: step >= 1, qpqInv: step !== 1 };
}

/**
 * The cylinder about n to draw. At once, q p q⁻¹ stays at the height of p, so a short cylinder
 * around that circle is enough (and less translucent area to fill). The steps slide along it,
 * by as much as the left action does, so they get derive's full left cylinder.
 */
export function cylinderFor(d: Derived, step: ConjStep): CylinderShape {
  if (step !== 0) return d.leftCylinder;
  return { axis: d.n, radius: d.cone.radius, halfHeight: Math.abs(d.cone.height) + 0.3 };
}

/**
 * The sandwich the chapter leads with in the reader's sense: active q p q⁻¹ turns p by 2φ about
 * n; passive q⁻¹ p q gives p's coordinates in the frame turned by q (DESIGN.md, item 14).
 */
export function leadRow(sense: RotationSense): 'qpqInv' | 'qInvPq' {
  return sense === 'passive' ? 'qInvPq' : 'qpqInv';
}

/** The value of leadRow(sense): q p q⁻¹ (active) or q⁻¹ p q (passive). */
export function leadProduct(d: Derived, sense: RotationSense): Quat {
  return d[leadRow(sense)];
}

/**
 * The passive sense has no two steps: the frame turns by q at once, so the step shown is 0
 * whatever the link says; the active sense shows the step chosen.
 */
export function stepIn(step: number, sense: RotationSense): ConjStep {
  return sense === 'passive' ? 0 : asConjStep(step);
}

/** The x, y and z axes turned by q: x′ = R(q) e_x, y′ = R(q) e_y, z′ = R(q) e_z. */
export interface TurnedAxes {
  readonly x: Vec3;
  readonly y: Vec3;
  readonly z: Vec3;
}

const axesCache = new WeakMap<Derived, TurnedAxes>();

/** The frame that q turns (the passive picture): each world axis turned by 2φ about n. */
export function turnedAxes(d: Derived): TurnedAxes {
  const cached = axesCache.get(d);
  if (cached) return cached;
  const axes = {
    x: rotate(d.q, vec3(1, 0, 0)),
    y: rotate(d.q, vec3(0, 1, 0)),
    z: rotate(d.q, vec3(0, 0, 1)),
  };
  axesCache.set(d, axes);
  return axes;
}

/** The coordinates of v in the turned frame: its components along x′, y′ and z′. */
export function coordinatesIn(axes: TurnedAxes, v: Vec3): Vec3 {
  return vec3(dot(v, axes.x), dot(v, axes.y), dot(v, axes.z));
}
