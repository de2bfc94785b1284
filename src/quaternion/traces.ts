/**
 * Sampling the curves that the tips of products trace as one angle runs, straight into
 * preallocated buffers (xyz triplets), and the bookkeeping of which angles a trace has seen.
 * These are the hot paths: they allocate nothing per sample.
 */
import { wrapAngle } from './angles';
import type { Quat } from './quat';
import type { Vec3 } from './vec3';

/** A stretch of angles [from, to] in unwrapped radians, with to − from ≤ 2π. */
export interface AngleRange {
  readonly from: number;
  readonly to: number;
  /** The unwrapped angle last seen, so that crossing ±π keeps the range continuous. */
  readonly last: number;
}

/** A range that has seen only the angle `at`. */
export function startRange(at: number): AngleRange {
  return { from: at, to: at, last: at };
}

/**
 * The range after the angle moved to `angle` (any value; it is compared modulo 2π), taking
 * the shorter way round from the last angle seen. A range never grows past one full turn.
 */
export function extendRange(range: AngleRange, angle: number): AngleRange {
  const last = range.last + wrapAngle(angle - range.last);
  const from = Math.min(range.from, last);
  const to = Math.max(range.to, last);
  const full = 2 * Math.PI;
  if (to - from >= full) return { from: last - full, to: last, last };
  return { from, to, last };
}

function checkBuffer(out: Float32Array | Float64Array, count: number): void {
  if (!Number.isInteger(count) || count < 2 || out.length < count * 3) {
    throw new RangeError(
      `A trace needs at least 2 samples and room for 3 numbers each (count ${count}, buffer ${out.length}).`,
    );
  }
}

/**
 * Writes `count` samples of vec(q p), q = cos φ + n sin φ, for φ from `from` to `to`:
 * the left action of DESIGN.md geometry 1, an ellipse on the cylinder about n.
 * vec(qp) = cos φ·vec p + sin φ·(n × vec p) + p₀ sin φ·n.
 * Precondition: n is a unit vector. Returns `out`.
 */
export function leftActionTraceInto<T extends Float32Array | Float64Array>(
  out: T,
  n: Vec3,
  p: Quat,
  from: number,
  to: number,
  count: number,
): T {
  checkBuffer(out, count);
  const { x: nx, y: ny, z: nz } = n;
  const { w: p0, x: px, y: py, z: pz } = p;
  const cx = ny * pz - nz * py;
  const cy = nz * px - nx * pz;
  const cz = nx * py - ny * px;
  for (let i = 0; i < count; i++) {
    const phi = from + ((to - from) * i) / (count - 1);
    const c = Math.cos(phi);
    const s = Math.sin(phi);
    out[3 * i] = c * px + s * cx + p0 * s * nx;
    out[3 * i + 1] = c * py + s * cy + p0 * s * ny;
    out[3 * i + 2] = c * pz + s * cz + p0 * s * nz;
  }
  return out;
}

/**
 * Writes `count` samples of vec(q p), p = cos θ + m sin θ, for θ from `from` to `to`: the right
 * action of DESIGN.md geometry 2, on the cylinder about m.
 * vec(qp) = cos θ·vec q + sin θ·(vec q × m) + q₀ sin θ·m.
 * Precondition: m is a unit vector. Returns `out`.
 */
export function rightActionTraceInto<T extends Float32Array | Float64Array>(
  out: T,
  q: Quat,
  m: Vec3,
  from: number,
  to: number,
  count: number,
): T {
  checkBuffer(out, count);
  const { x: mx, y: my, z: mz } = m;
  const { w: q0, x: qx, y: qy, z: qz } = q;
  const cx = qy * mz - qz * my;
  const cy = qz * mx - qx * mz;
  const cz = qx * my - qy * mx;
  for (let i = 0; i < count; i++) {
    const theta = from + ((to - from) * i) / (count - 1);
    const c = Math.cos(theta);
    const s = Math.sin(theta);
    out[3 * i] = c * qx + s * cx + q0 * s * mx;
    out[3 * i + 1] = c * qy + s * cy + q0 * s * my;
    out[3 * i + 2] = c * qz + s * cz + q0 * s * mz;
  }
  return out;
}

/**
 * Writes `count` samples of vec(q p q⁻¹), q = cos φ + n sin φ, for φ from `from` to `to`:
 * vec p turned by 2φ about n, a circle on the cylinder about n (DESIGN.md geometry 4).
 * Rodrigues: v cos 2φ + (n × v) sin 2φ + n (n·v)(1 − cos 2φ). Precondition: n is a unit vector.
 */
export function conjugationTraceInto<T extends Float32Array | Float64Array>(
  out: T,
  n: Vec3,
  p: Quat,
  from: number,
  to: number,
  count: number,
): T {
  checkBuffer(out, count);
  const { x: nx, y: ny, z: nz } = n;
  const { x: px, y: py, z: pz } = p;
  const cx = ny * pz - nz * py;
  const cy = nz * px - nx * pz;
  const cz = nx * py - ny * px;
  const along = nx * px + ny * py + nz * pz;
  for (let i = 0; i < count; i++) {
    const phi = from + ((to - from) * i) / (count - 1);
    const c = Math.cos(2 * phi);
    const s = Math.sin(2 * phi);
    const k = along * (1 - c);
    out[3 * i] = c * px + s * cx + k * nx;
    out[3 * i + 1] = c * py + s * cy + k * ny;
    out[3 * i + 2] = c * pz + s * cz + k * nz;
  }
  return out;
}

/**
 * How many samples to draw a trace over [from, to] with: `perTurn` per full turn, at least 2,
 * and never more than one full turn's worth (perTurn + 1), which is what its buffer holds.
 * (Rounding must not let a full turn ask for perTurn + 2.)
 */
export function traceSampleCount(from: number, to: number, perTurn: number): number {
  const span = Math.min(Math.max(to - from, 0), 2 * Math.PI);
  return Math.min(perTurn + 1, Math.max(2, Math.ceil((span / (2 * Math.PI)) * perTurn) + 1));
}
