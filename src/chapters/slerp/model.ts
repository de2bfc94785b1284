/**
 * What the slerp chapter shows, from the core only (DESIGN.md, item 13): the two orientations,
 * the four ways from one to the other (slerp the short and the long way, nlerp, Euler XYZ), each
 * as a path of the ball of rotations and as an angular speed over t, and the numbers of
 * slerp(q₀, q₁, t) = q₀ (q₀⁻¹ q₁)^t at the current t.
 */
import {
  angularSpeed,
  fromPolar,
  type Interpolation,
  interpolation,
  type Quat,
  rotationBallPoint,
  type SlerpSteps,
  slerpSteps,
  toBallPoint,
  type Vec3,
} from '../../quaternion';
import { type BallPath, ballPath } from '../../scene/ballPath';
import { dieModel, type SolidModel } from '../../scene/solidModel';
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
const PATH_SAMPLES = 200;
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
  for (const m of SLERP_METHODS) {
    at[m] = way.paths[m](t);
    ballAt[m] = rotationBallPoint(at[m]);
    speedAt[m] = angularSpeed(way.paths[m], t);
  }
  return {
    t,
    at,
    ballAt,
    speedAt,
    steps: slerpSteps(way.q0, way.shortEnd, t),
    longSteps: slerpSteps(way.q0, way.longEnd, t),
    turned: way.shortTurn * t,
  };
}

/** The axis and quaternion angle of q, as (5.1) reads them (for a readout). */
export function polarOf(q: Quat): { axis: Vec3 | undefined; phi: number } {
  const b = toBallPoint(q);
  return { axis: b.axis, phi: b.phi };
}

export const DIE: SolidModel = dieModel(0.5);
