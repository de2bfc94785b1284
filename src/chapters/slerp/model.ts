/**
 * What the slerp chapter shows, from the core only (DESIGN.md, item 13): the two orientations,
 * the four ways from one to the other (slerp the short and the long way, nlerp, Euler XYZ), each
 * as a path of the ball of rotations and as an angular speed over t, and the numbers of
 * slerp(q₀, q₁, t) = q₀ (q₀⁻¹ q₁)^t at the current t.
 */
import {
  angularSpeed,
  dotQuat,
  fromPolar,
  type Interpolation,
  interpolation,
  neg,
  type Quat,
  rotationBallPoint,
  type SlerpSteps,
  type SnippetOperation,
  slerpSteps,
  stereographic,
  toBallPoint,
  type Vec3,
} from '../../quaternion';
import { type BallPath, ballPath } from '../../scene/ballPath';
import { dieModel, type SolidModel } from '../../scene/solidModel';
import { CLIP_RADIUS, clippedRuns, FADE_RADIUS } from '../../scene/stereographicView';
import { SLERP_METHODS, type SlerpMethod, type SlerpSlice } from './state';

/** The time t ∈ [0, 1] of the interpolation for the page's φ: t = |φ|/180°. */
export function timeOf(phi: number): number {
  return Math.min(1, Math.abs(phi) / Math.PI);
}

/** The page's φ for the time t (clamped to [0, 1]). */
export function phiOf(t: number): number {
  return Math.min(1, Math.max(0, t)) * Math.PI;
}

/** Samples of each path in the ball, and of each speed curve. */
export const PATH_SAMPLES = 200;
export const SPEED_SAMPLES = 100;

export interface SlerpModel {
  readonly way: Interpolation;
  /** Each way's path in the ball of rotations. */
  readonly balls: { readonly [M in SlerpMethod]: BallPath };
  /** Each way's angular speed (radians per unit t) at t = k / SPEED_SAMPLES. */
  readonly speeds: { readonly [M in SlerpMethod]: readonly number[] };
  /** The largest and smallest speed of each way over [0, 1]. */
  readonly speedRange: { readonly [M in SlerpMethod]: readonly [number, number] };
  /** The ends as points of the ball. */
  readonly ball0: Vec3;
  readonly ball1: Vec3;
  /** The Euler path meets gimbal lock (|y| within 1° of 90° at an end). */
  readonly nearLock: boolean;
  /** The same ways on the 3-sphere, projected from −1. */
  readonly sphere: SlerpSphere;
}

/** The ways drawn on the 3-sphere: all but nlerp, which runs on slerp's own arc. */
export const SPHERE_DRAWN = ['short', 'long', 'euler'] as const;

/**
 * The ways from q₀ as quaternions, not only rotations: slerp ends at the short end (±q₁) or the
 * long one (∓q₁); the Euler blend is taken with the sign that starts it at q₀ itself, so it is
 * continuous from q₀ and ends at q₁ or −q₁, whichever its angles reach.
 */
export interface SlerpSphere {
  /** Each way's path σ(path(t)), cut to CLIP_RADIUS: the runs to draw (an arc may be cut in two). */
  readonly runs: { readonly [M in (typeof SPHERE_DRAWN)[number]]: readonly Float32Array[] };
  /** The same cut to FADE_RADIUS: what the view is framed to. */
  readonly framed: readonly Float32Array[];
  /** σ of q₀, q₁ and −q₁ (null at −1, at infinity). */
  readonly q0: Vec3 | null;
  readonly q1: Vec3 | null;
  readonly minusQ1: Vec3 | null;
  /** The sign that puts the Euler blend's start at q₀ (not −q₀). */
  readonly eulerSign: 1 | -1;
}

function sphereOf(way: Interpolation): SlerpSphere {
  const e0 = way.paths.euler(0);
  const eulerSign = dotQuat(e0, way.q0) < 0 ? -1 : 1;
  const runs = {} as Record<(typeof SPHERE_DRAWN)[number], Float32Array[]>;
  const framed: Float32Array[] = [];
  for (const m of SPHERE_DRAWN) {
    // A way that stands still (q₀ = ±q₁ for slerp the short way) draws no line, only its point.
    const still = m === 'short' && way.kind !== 'general';
    const samples = Array.from({ length: PATH_SAMPLES + 1 }, (_, k) =>
      stereographic(sphereAt(way, eulerSign, m, k / PATH_SAMPLES)),
    );
    runs[m] = still ? [] : clippedRuns(samples, CLIP_RADIUS);
    if (!still && m !== 'euler') framed.push(...clippedRuns(samples, FADE_RADIUS));
  }
  return {
    runs,
    framed,
    q0: stereographic(way.q0),
    q1: stereographic(way.q1),
    minusQ1: stereographic(neg(way.q1)),
    eulerSign,
  };
}

/** Way m's quaternion at t as the 3-sphere view draws it (the Euler blend's sign fixed). */
function sphereAt(way: Interpolation, eulerSign: 1 | -1, m: SlerpMethod, t: number): Quat {
  const q = way.paths[m](t);
  return m === 'euler' && eulerSign < 0 ? neg(q) : q;
}

let cache: { key: string; model: SlerpModel } | null = null;

/** The chapter's paths for the slice's two orientations, kept for the last pair. */
export function slerpModel(slice: SlerpSlice): SlerpModel {
  const { n0, phi0, n1, phi1 } = slice;
  const key = `${n0.x},${n0.y},${n0.z},${phi0},${n1.x},${n1.y},${n1.z},${phi1}`;
  if (cache?.key === key) return cache.model;
  const way = interpolation(fromPolar(n0, phi0), fromPolar(n1, phi1));
  const balls = {} as Record<SlerpMethod, BallPath>;
  const speeds = {} as Record<SlerpMethod, number[]>;
  const speedRange = {} as Record<SlerpMethod, readonly [number, number]>;
  for (const m of SLERP_METHODS) {
    const path = way.paths[m];
    balls[m] = ballPath(path, 0, 1, PATH_SAMPLES);
    const v = Array.from({ length: SPEED_SAMPLES + 1 }, (_, k) =>
      angularSpeed(path, k / SPEED_SAMPLES),
    );
    speeds[m] = v;
    speedRange[m] = [Math.min(...v), Math.max(...v)];
  }
  const lock = (y: number) => Math.abs(Math.abs(y) - Math.PI / 2) < Math.PI / 180;
  const model: SlerpModel = {
    way,
    balls,
    speeds,
    speedRange,
    ball0: rotationBallPoint(way.q0),
    ball1: rotationBallPoint(way.q1),
    nearLock: lock(way.euler0.y) || lock(way.euler1.y),
    sphere: sphereOf(way),
  };
  cache = { key, model };
  return model;
}

export interface SlerpNow {
  readonly t: number;
  /** Each way's orientation at t, and its point of the ball. */
  readonly at: { readonly [M in SlerpMethod]: Quat };
  readonly ballAt: { readonly [M in SlerpMethod]: Vec3 };
  readonly speedAt: { readonly [M in SlerpMethod]: number };
  /** Each way's point on the 3-sphere view, σ of its quaternion (null at −1). */
  readonly sphereAt: { readonly [M in SlerpMethod]: Vec3 | null };
  /** q₀ (q₀⁻¹ q₁′)^t to the short end q₁′ and to the long end −q₁′. */
  readonly steps: SlerpSteps;
  readonly longSteps: SlerpSteps;
  /** The rotation angle of the short slerp so far, 2Ω t. */
  readonly turned: number;
}

/** The numbers at time t. */
export function slerpNow(model: SlerpModel, t: number): SlerpNow {
  const { way } = model;
  const at = {} as Record<SlerpMethod, Quat>;
  const ballAt = {} as Record<SlerpMethod, Vec3>;
  const speedAt = {} as Record<SlerpMethod, number>;
  const sphereAtT = {} as Record<SlerpMethod, Vec3 | null>;
  for (const m of SLERP_METHODS) {
    at[m] = way.paths[m](t);
    ballAt[m] = rotationBallPoint(at[m]);
    speedAt[m] = angularSpeed(way.paths[m], t);
    sphereAtT[m] = stereographic(sphereAt(way, model.sphere.eulerSign, m, t));
  }
  return {
    t,
    at,
    ballAt,
    speedAt,
    sphereAt: sphereAtT,
    steps: slerpSteps(way.q0, way.shortEnd, t),
    longSteps: slerpSteps(way.q0, way.longEnd, t),
    turned: way.shortTurn * t,
  };
}

/** "Copy as code": slerp(q₀, q₁, t) the short way, the value the readout "short way" shows. */
export function slerpOperation(model: SlerpModel, t: number): SnippetOperation {
  return { kind: 'slerp', q: model.way.q0, p: model.way.q1, t };
}

/** The axis and quaternion angle of q, as (5.1) reads them (for a readout). */
export function polarOf(q: Quat): { axis: Vec3 | undefined; phi: number } {
  const b = toBallPoint(q);
  return { axis: b.axis, phi: b.phi };
}

export const DIE: SolidModel = dieModel(0.5);
