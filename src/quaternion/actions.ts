/**
 * The two readings of one product qp, term by term: q acting on p from the left as φ runs
 * (DESIGN.md geometry 1), and p acting on q from the right as θ runs (geometry 2). Each also
 * names why its cylinder has shrunk to its axis line, when it has.
 */
import type { Derived } from './derive';
import { vectorPart } from './quat';
import { ZERO_RADIUS } from './tolerances';
import { cross, dot, type Vec3 } from './vec3';

/** vec(qp) = cos φ·vec p + sin φ·(n × vec p) + p₀ sin φ·n, term by term. */
export interface LeftActionTerms {
  /** cos φ = q₀. */
  readonly cosPhi: number;
  /** sin φ = vec q · n. */
  readonly sinPhi: number;
  /** φ read back from q = cos φ + n sin φ, in (−π, π]: the φ of the same moment as q. */
  readonly phi: number;
  readonly vp: Vec3;
  readonly nCrossVp: Vec3;
  /** p₀ sin φ, the coefficient of n. */
  readonly p0SinPhi: number;
  readonly n: Vec3;
  /** The sum of the three terms: vec(qp), read from the product itself. */
  readonly vqp: Vec3;
}

/** The three terms of vec(qp) seen as q acting on p from the left. */
export function leftActionTerms(d: Derived): LeftActionTerms {
  const vp = vectorPart(d.p);
  const sinPhi = dot(vectorPart(d.q), d.n);
  return {
    cosPhi: d.q.w,
    sinPhi,
    phi: Math.atan2(sinPhi, d.q.w),
    vp,
    nCrossVp: cross(d.n, vp),
    p0SinPhi: d.p.w * sinPhi,
    n: d.n,
    vqp: vectorPart(d.qp),
  };
}

/** vec(qp) = cos θ·vec q + sin θ·(vec q × m) + q₀ sin θ·m, term by term. */
export interface RightActionTerms {
  /** cos θ = p₀. */
  readonly cosTheta: number;
  /** sin θ = vec p · m. */
  readonly sinTheta: number;
  readonly vq: Vec3;
  readonly vqCrossM: Vec3;
  /** q₀ sin θ, the coefficient of m. */
  readonly q0SinTheta: number;
  readonly m: Vec3;
  /** The sum of the three terms: vec(qp), read from the product itself. */
  readonly vqp: Vec3;
}

/** The three terms of vec(qp) seen as p acting on q from the right. */
export function rightActionTerms(d: Derived): RightActionTerms {
  const vq = vectorPart(d.q);
  const sinTheta = dot(vectorPart(d.p), d.m);
  return {
    cosTheta: d.p.w,
    sinTheta,
    vq,
    vqCrossM: cross(vq, d.m),
    q0SinTheta: d.q.w * sinTheta,
    m: d.m,
    vqp: vectorPart(d.qp),
  };
}

/** Which sentence a degenerate left cylinder needs, if any. */
export type LeftDegeneracy = 'none' | 'pIsScalar' | 'pAlongN';

/**
 * vec p = 0 (p = ±1), or vec p along n: either way the cylinder about n is its axis line.
 * vec p counts as zero below ZERO_RADIUS, since the radius |vec p⊥n| is at most |vec p|.
 */
export function leftDegeneracy(d: Derived): LeftDegeneracy {
  if (d.leftCylinder.radius >= ZERO_RADIUS) return 'none';
  const vp = vectorPart(d.p);
  return dot(vp, vp) < ZERO_RADIUS * ZERO_RADIUS ? 'pIsScalar' : 'pAlongN';
}

/** Which sentence a degenerate right cylinder needs, if any. */
export type RightDegeneracy = 'none' | 'qIsScalar' | 'qAlongM';

/**
 * vec q = 0 (q = ±1), or vec q along m: either way the cylinder about m is its axis line.
 * vec q counts as zero below ZERO_RADIUS, since the radius |vec q⊥m| is at most |vec q|.
 */
export function rightDegeneracy(d: Derived): RightDegeneracy {
  if (d.rightCylinder.radius >= ZERO_RADIUS) return 'none';
  const vq = vectorPart(d.q);
  return dot(vq, vq) < ZERO_RADIUS * ZERO_RADIUS ? 'qIsScalar' : 'qAlongM';
}
