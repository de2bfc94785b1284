/**
 * The worked example of §7: turn the point p = (1, 2, 3)/√14 of the unit sphere about the axis
 * n = (−1, 1, 1)/√3 with q = cos φ + n sin φ, computed the article's way: pq first, then
 * q⁻¹(pq). With the article's φ = 70° this turns by −140° about n (DESIGN.md geometry 8):
 * the rotation is 2φ, and q⁻¹ p q turns the other way from q p q⁻¹.
 */
import { degToRad } from './angles';
import { fromPolar } from './polar';
import { conj, fromVector, mul, type Quat, vectorPart } from './quat';
import { cross, dot, length, normalizeVec3, perpendicularPart, type Vec3, vec3 } from './vec3';

/** The article's data: the point and the axis before normalising, and the two angles. */
export const WORKED_EXAMPLE = Object.freeze({
  /** The direction of the point p, (1, 2, 3). */
  point: Object.freeze(vec3(1, 2, 3)),
  /** The direction of the axis n, (−1, 1, 1). */
  axis: Object.freeze(vec3(-1, 1, 1)),
  /** The quaternion angle the article uses, 70°: it rotates by 140°. */
  phi: degToRad(70),
  /** The quaternion angle of the 70° rotation the article meant: 35°. */
  meantPhi: degToRad(35),
});

/** Every intermediate number of the example, for one quaternion angle φ. */
export interface WorkedExample {
  /** The quaternion angle φ, radians. */
  readonly phi: number;
  /** |(1, 2, 3)| = √14 and |(−1, 1, 1)| = √3: the normalising lengths. */
  readonly pointLength: number;
  readonly axisLength: number;
  /** The unit point and the unit axis. */
  readonly pointUnit: Vec3;
  readonly n: Vec3;
  /** p as a pure quaternion (its own angle θ is 90°). */
  readonly p: Quat;
  /** q = cos φ + n sin φ and q⁻¹ = q̄. */
  readonly q: Quat;
  readonly qInv: Quat;
  /** The first product of the article, pq. */
  readonly pq: Quat;
  /** The article's answer q⁻¹(pq): a pure quaternion, p turned by −2φ about n. */
  readonly result: Quat;
  /** Signed turn of `result` from p about n, radians in (−π, π]. */
  readonly resultTurn: number;
  /** q p q⁻¹ = (qp)q⁻¹ for comparison: p turned by +2φ about n. */
  readonly conjugated: Quat;
  readonly conjugatedTurn: number;
}

/**
 * The signed angle, about the unit axis `axis` and by the right-hand rule, that takes the part
 * of `from` perpendicular to the axis to the part of `to` perpendicular to it, in (−π, π].
 * Defined as 0 when either perpendicular part vanishes (a point on the axis does not turn).
 */
export function signedTurnAbout(from: Vec3, to: Vec3, axis: Vec3): number {
  const a = perpendicularPart(from, axis);
  const b = perpendicularPart(to, axis);
  if (!(length(a) > 1e-12) || !(length(b) > 1e-12)) return 0;
  const angle = Math.atan2(dot(cross(a, b), axis), dot(a, b));
  // atan2 gives −π for a half turn with a tiny negative sine; report it as +π like wrapAngle.
  return angle <= -Math.PI ? Math.PI : angle;
}

/**
 * The article's example, step by step, for the quaternion angle φ (radians, any finite value;
 * φ = WORKED_EXAMPLE.phi is the article's, WORKED_EXAMPLE.meantPhi the 70° rotation).
 */
export function workedExample(phi: number): WorkedExample {
  const { point, axis } = WORKED_EXAMPLE;
  const pointUnit = normalizeVec3(point, 'point');
  const n = normalizeVec3(axis, 'axis');
  const p = fromVector(pointUnit);
  const q = fromPolar(n, phi);
  const qInv = conj(q);
  const pq = mul(p, q);
  const result = mul(qInv, pq);
  const conjugated = mul(mul(q, p), qInv);
  return {
    phi,
    pointLength: length(point),
    axisLength: length(axis),
    pointUnit,
    n,
    p,
    q,
    qInv,
    pq,
    result,
    resultTurn: signedTurnAbout(pointUnit, vectorPart(result), n),
    conjugated,
    conjugatedTurn: signedTurnAbout(pointUnit, vectorPart(conjugated), n),
  };
}
