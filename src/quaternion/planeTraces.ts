/**
 * The 2+2 planes (6.7) under the left action: how far each plane of qp has turned from p's,
 * and the curves the two planes of qp trace as φ runs, seen in a chosen frame.
 * In q's special frame both planes turn by exactly φ (6.18); in other frames they need not.
 */
import { wrapAngle } from './angles';
import { absComplex, argComplex } from './complex';
import { splitTwoPlusTwo } from './planes';
import type { Quat } from './quat';
import { ZERO_PART } from './tolerances';
import type { Vec3 } from './vec3';

/** The angle each plane turned by from `before` to `after`; null where a part is zero. */
export interface PlaneTurn {
  /** arg(after₀₃) − arg(before₀₃), wrapped into (−π, π]. */
  readonly wz: number | null;
  /** arg(after₁₂) − arg(before₁₂), wrapped into (−π, π]. */
  readonly xy: number | null;
}

/**
 * How far each 2+2 plane turned from `before` to `after`, with the convention of
 * `splitTwoPlusTwo`: wz = w + k z and xy = x + k y (the xy part written to the left of i).
 * A plane whose part is shorter than `epsilon` in either quaternion has no angle: null.
 * In q's special frame, planeTurn(p, qp) = { wz: φ, xy: φ } modulo 2π (6.18).
 */
export function planeTurn(before: Quat, after: Quat, epsilon = ZERO_PART): PlaneTurn {
  const a = splitTwoPlusTwo(before);
  const b = splitTwoPlusTwo(after);
  const turn = (from: typeof a.wz, to: typeof a.wz) =>
    absComplex(from) < epsilon || absComplex(to) < epsilon
      ? null
      : wrapAngle(argComplex(to) - argComplex(from));
  return { wz: turn(a.wz, b.wz), xy: turn(a.xy, b.xy) };
}

/** Numbers written per sample by `leftActionPlaneTraceInto`: w, z, x, y. */
export const PLANE_SAMPLE_STRIDE = 4;

/**
 * Writes `count` samples of R (q p) R⁻¹, q = cos φ + n sin φ, for φ from `from` to `to`, as
 * the two planes (w, z, x, y) per sample: the (w, z) point then the (x, y) point. R is the
 * frame to show them in (the identity for the world). The hot path of the 2+2 panels: it
 * allocates nothing, and reads every input into locals before writing `out`.
 * qp = (cos φ p₀ − sin φ n·vec p) + cos φ vec p + sin φ (n × vec p) + p₀ sin φ n.
 * Preconditions: n is a unit vector, R a unit quaternion, count ≥ 2 and `out` holds
 * 4·count numbers; otherwise a RangeError. Returns `out`.
 */
export function leftActionPlaneTraceInto<T extends Float32Array | Float64Array>(
  out: T,
  n: Vec3,
  p: Quat,
  frame: Quat,
  from: number,
  to: number,
  count: number,
): T {
  return actionPlaneTraceInto(out, 1, n, p, frame, from, to, count);
}

/**
 * As leftActionPlaneTraceInto, for R (p q) R⁻¹, the right action: the same but for the sign of
 * the cross product, pq = (cos φ p₀ − sin φ n·vec p) + cos φ vec p + sin φ (vec p × n) + p₀ sin φ n.
 */
export function rightActionPlaneTraceInto<T extends Float32Array | Float64Array>(
  out: T,
  n: Vec3,
  p: Quat,
  frame: Quat,
  from: number,
  to: number,
  count: number,
): T {
  return actionPlaneTraceInto(out, -1, n, p, frame, from, to, count);
}

/** The two traces: `side` is +1 for q p (n × vec p) and −1 for p q (vec p × n). */
function actionPlaneTraceInto<T extends Float32Array | Float64Array>(
  out: T,
  side: 1 | -1,
  n: Vec3,
  p: Quat,
  frame: Quat,
  from: number,
  to: number,
  count: number,
): T {
  if (!Number.isInteger(count) || count < 2 || out.length < count * PLANE_SAMPLE_STRIDE) {
    throw new RangeError(
      `A plane trace needs at least 2 samples and room for 4 numbers each (count ${count}, buffer ${out.length}).`,
    );
  }
  const { x: nx, y: ny, z: nz } = n;
  const { w: p0, x: px, y: py, z: pz } = p;
  const cx = side * (ny * pz - nz * py);
  const cy = side * (nz * px - nx * pz);
  const cz = side * (nx * py - ny * px);
  const along = nx * px + ny * py + nz * pz;
  // The rotation matrix of R, rows (m00 m01 m02), …: R v R⁻¹ = M v.
  const { w: rw, x: rx, y: ry, z: rz } = frame;
  const m00 = 1 - 2 * (ry * ry + rz * rz);
  const m01 = 2 * (rx * ry - rw * rz);
  const m02 = 2 * (rx * rz + rw * ry);
  const m10 = 2 * (rx * ry + rw * rz);
  const m11 = 1 - 2 * (rx * rx + rz * rz);
  const m12 = 2 * (ry * rz - rw * rx);
  const m20 = 2 * (rx * rz - rw * ry);
  const m21 = 2 * (ry * rz + rw * rx);
  const m22 = 1 - 2 * (rx * rx + ry * ry);
  for (let i = 0; i < count; i++) {
    const phi = from + ((to - from) * i) / (count - 1);
    const c = Math.cos(phi);
    const s = Math.sin(phi);
    const vx = c * px + s * cx + p0 * s * nx;
    const vy = c * py + s * cy + p0 * s * ny;
    const vz = c * pz + s * cz + p0 * s * nz;
    const k = PLANE_SAMPLE_STRIDE * i;
    out[k] = c * p0 - s * along;
    out[k + 1] = m20 * vx + m21 * vy + m22 * vz;
    out[k + 2] = m00 * vx + m01 * vy + m02 * vz;
    out[k + 3] = m10 * vx + m11 * vy + m12 * vz;
  }
  return out;
}
