/**
 * The product formula (5.2) taken apart: uv = u₀v₀ − (u, v) + u₀v + v₀u + [u, v]. Two scalar
 * terms make the scalar part of uv; three vectors, laid head to tail, make its vector part.
 */
import { fromScalarVector, type Quat, vectorPart } from './quat';
import { add, cross, dot, scale, type Vec3 } from './vec3';

/** The five terms of (5.2) and their sum. */
export interface ProductTerms {
  /** u₀v₀: the product of the scalar parts. */
  readonly u0v0: number;
  /** −(u, v): minus the scalar product of the vector parts. */
  readonly minusDot: number;
  /** u₀v: v's vector part stretched by u's scalar part. */
  readonly u0v: Vec3;
  /** v₀u: u's vector part stretched by v's scalar part. */
  readonly v0u: Vec3;
  /** [u, v]: the vector product of the vector parts, right-handed. */
  readonly cross: Vec3;
  /** The sum of all five: the Hamilton product uv, equal to mul(u, v) to rounding. */
  readonly sum: Quat;
}

/** The terms of (5.2) for any quaternions u and v (Hamilton; the order matters only in [u, v]). */
export function productTerms(u: Quat, v: Quat): ProductTerms {
  const uVec = vectorPart(u);
  const vVec = vectorPart(v);
  const u0v0 = u.w * v.w;
  const minusDot = -dot(uVec, vVec);
  const u0v = scale(vVec, u.w);
  const v0u = scale(uVec, v.w);
  const uxv = cross(uVec, vVec);
  return {
    u0v0,
    minusDot,
    u0v,
    v0u,
    cross: uxv,
    sum: fromScalarVector(u0v0 + minusDot, add(add(u0v, v0u), uxv)),
  };
}
