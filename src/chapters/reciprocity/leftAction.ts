/**
 * The left-action reading of the product (DESIGN.md geometry 1), for the reciprocity picture:
 * the three terms of vec(qp) as φ runs, composed from the core only.
 */
import { cross, type Derived, dot, type Vec3, vectorPart } from '../../quaternion';
import { ZERO_RADIUS } from '../right/rightAction';

/** vec(qp) = cos φ·vec p + sin φ·(n × vec p) + p₀ sin φ·n, term by term. */
export interface LeftActionTerms {
  /** cos φ = q₀. */
  readonly cosPhi: number;
  /** sin φ = vec q · n. */
  readonly sinPhi: number;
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
    vp,
    nCrossVp: cross(d.n, vp),
    p0SinPhi: d.p.w * sinPhi,
    n: d.n,
    vqp: vectorPart(d.qp),
  };
}

/** Which sentence a degenerate left cylinder needs, if any. */
export type LeftDegeneracy = 'none' | 'pIsScalar' | 'pAlongN';

/** vec p = 0 (p = ±1), or vec p along n: either way the cylinder about n is its axis line. */
export function leftDegeneracy(d: Derived): LeftDegeneracy {
  if (d.leftCylinder.radius >= ZERO_RADIUS) return 'none';
  const vp = vectorPart(d.p);
  return dot(vp, vp) < ZERO_RADIUS * ZERO_RADIUS ? 'pIsScalar' : 'pAlongN';
}
