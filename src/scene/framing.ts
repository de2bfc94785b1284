/**
 * How a chapter says what its view must show (DESIGN.md, Architecture, "Views"): its main
 * arrows and traces in the coordinates the scene shows them in, from which the camera is placed
 * (quaternion/viewFraming.ts, scene/FramedCamera.tsx). Helpers to build such a picture.
 */
import {
  anyPerpendicular,
  type CylinderShape,
  cross,
  type Derived,
  type FramingPose,
  type FramingSpec,
  type Quat,
  rotate,
  scale,
  type Vec3,
  vec3,
  vectorPart,
} from '../quaternion';
import type { AppState } from '../state/store';
import type { CurveSampler } from './ActionTraces';
import { chosenFrame } from './framePick';

export interface ChapterFraming {
  /**
   * Besides the chapter and its frame, what changes the picture wholesale (for example which
   * of two views is shown): when it changes, the view is framed anew and an orbit is let go.
   */
  readonly rule?: (state: AppState) => string;
  /** What the view of this state must show. */
  readonly spec: (derived: Derived, state: AppState) => FramingSpec;
}

/** Where the camera looked from before views were framed: kept where the geometry allows. */
export const DEFAULT_LOOK: Vec3 = vec3(3.1, -3.9, 2.4);

/** The ends of the coordinate axes (scene/CoordinateAxes.tsx draws them 1.35 long). */
const AXES_REACH = 1.35;
export const AXES_EXTENT: readonly Vec3[] = [
  vec3(AXES_REACH, 0, 0),
  vec3(-AXES_REACH, 0, 0),
  vec3(0, AXES_REACH, 0),
  vec3(0, -AXES_REACH, 0),
  vec3(0, 0, AXES_REACH),
  vec3(0, 0, -AXES_REACH),
];

/** Samples per full turn of a trace, for framing: its plane and its reach. */
const FRAMING_SAMPLES = 48;

/** The whole curve a sampler draws over a full turn of its angle, as points. */
export function wholeCurve(sample: CurveSampler, d: Derived): Vec3[] {
  const out = new Float32Array(3 * FRAMING_SAMPLES);
  sample(out, d, -Math.PI, Math.PI * (1 - 2 / FRAMING_SAMPLES), FRAMING_SAMPLES);
  const points: Vec3[] = [];
  for (let i = 0; i < FRAMING_SAMPLES; i++)
    points.push(vec3(out[3 * i] ?? 0, out[3 * i + 1] ?? 0, out[3 * i + 2] ?? 0));
  return points;
}

/** A picture turned by the frame's rotation r, as a FrameGroup with that rotation draws it. */
export function turnedPose(r: Quat, pose: FramingPose): FramingPose {
  return {
    arrows: pose.arrows.map((a) => rotate(r, a)),
    traces: pose.traces.map((trace) => trace.map((point) => rotate(r, point))),
  };
}

/** Points round both rims of a drawn cylinder: it must be in view whole. */
export function cylinderRims(c: CylinderShape): Vec3[] {
  const u = anyPerpendicular(c.axis);
  const v = cross(c.axis, u);
  const points: Vec3[] = [];
  for (const end of [c.halfHeight, -c.halfHeight])
    for (let i = 0; i < 12; i++) {
      const a = (Math.PI * i) / 6;
      const [cu, cv] = [c.radius * Math.cos(a), c.radius * Math.sin(a)];
      points.push(
        vec3(
          c.axis.x * end + u.x * cu + v.x * cv,
          c.axis.y * end + u.y * cu + v.y * cv,
          c.axis.z * end + u.z * cu + v.z * cv,
        ),
      );
    }
  return points;
}

/** One picture, with the axes' ends in view and the default look preferred. */
export function framingOf(
  poses: readonly FramingPose[],
  extent: readonly Vec3[] = [],
): FramingSpec {
  return { poses, extent: [...AXES_EXTENT, ...extent], preferred: DEFAULT_LOOK };
}

/** How far an axis line is drawn beyond its cylinder's rims. */
const AXIS_BEYOND_RIM = 0.25;

/**
 * The view of a chapter that draws q, p, qp, the axes n and m, and the cylinders on which qp
 * runs as each of `drawn` turns it: the arrows apart, each ellipse seen broadside, each
 * cylinder whole with its axis line beyond its rims, in the chosen frame.
 */
export function cylindersFraming(
  drawn: readonly {
    readonly action: CurveSampler;
    readonly cylinder: (d: Derived) => CylinderShape;
  }[],
): ChapterFraming {
  return {
    spec: (d, s) => {
      const r = chosenFrame(d, s);
      const pose = turnedPose(r, {
        arrows: [vectorPart(d.q), vectorPart(d.p), vectorPart(d.qp), d.n, d.m],
        traces: drawn.map(({ action }) => wholeCurve(action, d)),
      });
      const ends = drawn.flatMap(({ cylinder }) => {
        const c = cylinder(d);
        const reach = c.halfHeight + AXIS_BEYOND_RIM;
        return [scale(c.axis, reach), scale(c.axis, -reach), ...cylinderRims(c)];
      });
      return framingOf(
        [pose],
        ends.map((v) => rotate(r, v)),
      );
    },
  };
}
