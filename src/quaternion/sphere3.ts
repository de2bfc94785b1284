/**
 * The 3-sphere seen stereographically (DESIGN.md, item 11). Unit quaternions are the points of
 * S³ ⊂ ℝ⁴; projected from −1 onto the 3-space w = 0, σ(x) = vec x / (1 + x₀), 1 goes to the
 * origin, −1 to infinity and the pure unit quaternions to the unit sphere. Left multiplication
 * by cos φ + n sin φ turns two orthogonal planes of ℝ⁴ by φ; its orbits (Hopf fibres) are great
 * circles, which σ takes to exact circles, or to lines when they pass through −1.
 */
import { mul, type Quat, quat } from './quat';
import { add, cross, dot, length, normalizeVec3, scale, sub, type Vec3, vec3 } from './vec3';

/**
 * How close to −1 a point may come before σ gives up on it: there 1 + x₀ < 1e−9 and |σ(x)|,
 * about 2/√(2(1 + x₀)), is beyond 4·10⁴, far outside any view.
 */
export const NEAR_MINUS_ONE = 1e-9;

/** σ(x) = vec x / (1 + x₀), or null where x is −1 (or within NEAR_MINUS_ONE of it). */
export function stereographic(x: Quat): Vec3 | null {
  const d = 1 + x.w;
  if (!(d > NEAR_MINUS_ONE)) return null;
  return vec3(x.x / d, x.y / d, x.z / d);
}

/** The inverse of σ: the unit quaternion whose projection is v. */
export function inverseStereographic(v: Vec3): Quat {
  const r2 = dot(v, v);
  const d = 1 + r2;
  return quat((1 - r2) / d, (2 * v.x) / d, (2 * v.y) / d, (2 * v.z) / d);
}

/** Which way a fibre goes round: t ↦ (cos t + n sin t) p, or t ↦ p (cos t + n sin t). */
export type FibreSide = 'left' | 'right';

/** The point at t of the fibre of `side` through the unit quaternion p, about the unit axis n. */
export function fibrePoint(side: FibreSide, n: Vec3, p: Quat, t: number): Quat {
  const s = Math.sin(t);
  const turn = quat(Math.cos(t), n.x * s, n.y * s, n.z * s);
  return side === 'left' ? mul(turn, p) : mul(p, turn);
}

/** A fibre as σ draws it: a circle, or a line when the great circle passes through −1. */
export type ProjectedFibre =
  | {
      readonly kind: 'circle';
      readonly center: Vec3;
      /** The unit normal of its plane, oriented by the direction t runs (right-hand rule). */
      readonly normal: Vec3;
      readonly radius: number;
    }
  | {
      readonly kind: 'line';
      /** The point of the line nearest the origin, and its unit direction as t runs. */
      readonly point: Vec3;
      readonly direction: Vec3;
    };

/**
 * How near to 1 p₀² + (n·vec p)² must be for the fibre to count as passing through −1: 1 minus
 * that sum is the square of the distance, in ℝ⁴, from −1 to the fibre's plane. Only rounding
 * (about 1e−16 for products of unit quaternions) is taken for 0: a circle of any finite radius
 * is a circle, though one of radius 10⁵ looks like a line near the origin.
 */
const THROUGH_MINUS_ONE = 1e-14;

/**
 * The exact shape σ makes of the fibre of `side` through the unit quaternion p about the unit
 * axis n. The fibre is the great circle spanned by a = p and b = n p (left) or p n (right); it
 * meets −1 when −1 lies in that plane, that is when a₀² + b₀² = 1.
 */
export function projectedFibre(side: FibreSide, n: Vec3, p: Quat): ProjectedFibre {
  const b = fibrePoint(side, n, p, Math.PI / 2);
  // The fibre's point nearest 1 (largest x₀) is at t = near; its point nearest −1 half a turn on.
  const near = Math.atan2(b.w, p.w);
  const at = (t: number) => stereographic(fibrePoint(side, n, p, t)) as Vec3;
  if (p.w * p.w + b.w * b.w > 1 - THROUGH_MINUS_ONE) {
    // Through −1: σ of the rest is a line through σ of the point nearest 1.
    const o = at(near);
    const direction = normalizeVec3(sub(at(near + 0.5), o), 'fibre direction');
    return { kind: 'line', point: o, direction };
  }
  // Three points a third of a turn apart, the first nearest 1, fix the circle; none is near −1.
  const third = (2 * Math.PI) / 3;
  return { kind: 'circle', ...circumcircle(at(near), at(near + third), at(near + 2 * third)) };
}

/**
 * The circle through a, b and c, in that order: its centre, radius and the normal by the
 * right-hand rule for a → b → c. Precondition: the points are not on one line.
 */
export function circumcircle(
  a: Vec3,
  b: Vec3,
  c: Vec3,
): { center: Vec3; normal: Vec3; radius: number } {
  const u = sub(b, a);
  const v = sub(c, a);
  const w = cross(u, v);
  const w2 = dot(w, w);
  // centre = a + (|u|² (v × w) + |v|² (w × u)) / (2 |w|²)
  const offset = scale(
    add(scale(cross(v, w), dot(u, u)), scale(cross(w, u), dot(v, v))),
    1 / (2 * w2),
  );
  return { center: add(a, offset), normal: scale(w, 1 / Math.sqrt(w2)), radius: length(offset) };
}

/**
 * The linking number of two closed polygons, by Gauss's double integral
 * (1/4π) ∮∮ (r₁ − r₂) · (dr₁ × dr₂) / |r₁ − r₂|³, summed over their segments' midpoints. It is
 * an integer for curves that do not meet; a few hundred points a curve give it to within 1e−2.
 */
export function linkingNumber(first: readonly Vec3[], second: readonly Vec3[]): number {
  let sum = 0;
  for (let i = 0; i < first.length; i++) {
    const a0 = first[i] as Vec3;
    const a1 = first[(i + 1) % first.length] as Vec3;
    const da = sub(a1, a0);
    const ma = scale(add(a0, a1), 0.5);
    for (let j = 0; j < second.length; j++) {
      const b0 = second[j] as Vec3;
      const b1 = second[(j + 1) % second.length] as Vec3;
      const r = sub(ma, scale(add(b0, b1), 0.5));
      const d = length(r);
      sum += dot(r, cross(da, sub(b1, b0))) / (d * d * d);
    }
  }
  return sum / (4 * Math.PI);
}

/** `count` points of σ of the fibre, t = 0 … 2π (exclusive); null where a point is at −1. */
export function sampleFibre(side: FibreSide, n: Vec3, p: Quat, count: number): (Vec3 | null)[] {
  return Array.from({ length: count }, (_, i) =>
    stereographic(fibrePoint(side, n, p, (2 * Math.PI * i) / count)),
  );
}
