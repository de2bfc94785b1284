/**
 * The 3D picture drawn flat, for a browser without WebGL: the same arrows and the full turn of
 * the chapter's trace, projected orthographically from the scene's starting camera. Pure, so it
 * is unit-tested; StaticFigure only draws what it returns.
 */
import {
  conjugationTraceInto,
  cross,
  type Derived,
  dot,
  leftActionTraceInto,
  normalizeVec3,
  type Quat,
  rightActionTraceInto,
  scale,
  type Vec3,
  vec3,
} from '../quaternion';

/** Where the 3D scene's camera starts (SceneCanvas), looking at the origin with z up. */
export const START_CAMERA: Vec3 = vec3(3.1, -3.9, 2.4);

export interface FlatView {
  /** Screen right and screen up, as unit vectors of space. */
  readonly right: Vec3;
  readonly up: Vec3;
}

/** The orthographic view from `camera` towards the origin, z up (as the 3D scene has it). */
export function flatView(camera: Vec3 = START_CAMERA): FlatView {
  const forward = normalizeVec3(scale(camera, -1));
  const zUp = vec3(0, 0, 1);
  // Looking straight down the z-axis, any right will do: take x.
  const side = cross(forward, zUp);
  const right = Math.hypot(side.x, side.y, side.z) < 1e-9 ? vec3(1, 0, 0) : normalizeVec3(side);
  return { right, up: cross(right, forward) };
}

export interface FlatPoint {
  readonly x: number;
  readonly y: number;
}

/** A point of space on the screen: x to the right, y upwards (flip it for SVG). */
export function project(view: FlatView, v: Vec3): FlatPoint {
  return { x: dot(v, view.right), y: dot(v, view.up) };
}

export type FlatRole = 'q' | 'p' | 'product';

export interface FlatArrow {
  readonly role: FlatRole;
  /** Its name as the scene labels it. */
  readonly name: string;
  readonly tip: FlatPoint;
  /** False for a zero vector part: it is said, not drawn. */
  readonly drawn: boolean;
}

export interface FlatPicture {
  readonly arrows: readonly FlatArrow[];
  /** Closed curves: the full turn of each trace the chapter shows. */
  readonly traces: readonly (readonly FlatPoint[])[];
  readonly axes: readonly { readonly name: 'x' | 'y' | 'z'; readonly tip: FlatPoint }[];
}

const SAMPLES = 96;
const AXIS_LENGTH = 1.6;

function vecOf(q: Quat): Vec3 {
  return vec3(q.x, q.y, q.z);
}

function curve(view: FlatView, fill: (out: Float64Array) => Float64Array): FlatPoint[] {
  const out = fill(new Float64Array(3 * SAMPLES));
  const points: FlatPoint[] = [];
  for (let i = 0; i < SAMPLES; i++) {
    points.push(project(view, vec3(out[3 * i] ?? 0, out[3 * i + 1] ?? 0, out[3 * i + 2] ?? 0)));
  }
  return points;
}

function arrow(view: FlatView, role: FlatRole, name: string, q: Quat): FlatArrow {
  const v = vecOf(q);
  return { role, name, tip: project(view, v), drawn: Math.hypot(v.x, v.y, v.z) > 1e-9 };
}

/** The traces a chapter's flat picture can draw: the full turn of each. */
export type FlatTrace = 'left' | 'right' | 'conjugation';

/** What a chapter's 3D scene looks like drawn flat: which product it shows, and its traces. */
export interface FlatSceneSpec {
  readonly product: 'qp' | 'qpq⁻¹';
  readonly traces: readonly FlatTrace[];
}

/** The flat picture of a chapter's 3D scene for the current q and p. */
export function flatPicture(spec: FlatSceneSpec, d: Derived, view = flatView()): FlatPicture {
  const turn = (fill: (out: Float64Array) => Float64Array) => curve(view, fill);
  const trace = (kind: FlatTrace) => {
    switch (kind) {
      case 'left':
        return turn((o) => leftActionTraceInto(o, d.n, d.p, -Math.PI, Math.PI, SAMPLES));
      case 'right':
        return turn((o) => rightActionTraceInto(o, d.q, d.m, -Math.PI, Math.PI, SAMPLES));
      case 'conjugation':
        // q p q⁻¹ turns vec p by 2φ about n: half a turn of φ is a whole circle.
        return turn((o) => conjugationTraceInto(o, d.n, d.p, -Math.PI / 2, Math.PI / 2, SAMPLES));
    }
  };
  const axes = (['x', 'y', 'z'] as const).map((name) => ({
    name,
    tip: project(
      view,
      vec3(
        name === 'x' ? AXIS_LENGTH : 0,
        name === 'y' ? AXIS_LENGTH : 0,
        name === 'z' ? AXIS_LENGTH : 0,
      ),
    ),
  }));
  const product = spec.product === 'qp' ? d.qp : d.qpqInv;
  return {
    axes,
    arrows: [
      arrow(view, 'q', 'q', d.q),
      arrow(view, 'p', 'p', d.p),
      arrow(view, 'product', spec.product, product),
    ],
    traces: spec.traces.map(trace),
  };
}
