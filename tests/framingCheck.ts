/** What a view of a framing spec shows, measured independently of how the view was chosen. */
import {
  cross,
  dot,
  FRAMING_THRESHOLDS,
  type FramingSpec,
  length,
  scale,
  sub,
  type Vec3,
} from '../src/quaternion';

export interface ViewReport {
  /** The least fraction of its length any arrow keeps across the line of sight. */
  readonly arrowFraction: number;
  /** The worst pair: its screen angle over the angle it is owed, min(15°, 0.7 × its angle). */
  readonly pairShare: number;
  /** The least |cos| between a trace's normal and the line of sight. */
  readonly traceFacing: number;
}

const unit = (v: Vec3) => scale(v, 1 / length(v));

/** The normal of a closed curve of points by its vector area; null when it has none. */
export function curveNormal(points: readonly Vec3[]): Vec3 | null {
  let x = 0;
  let y = 0;
  let z = 0;
  for (let i = 0; i < points.length; i++) {
    const c = cross(points[i] as Vec3, points[(i + 1) % points.length] as Vec3);
    x += c.x;
    y += c.y;
    z += c.z;
  }
  const size = Math.hypot(x, y, z);
  return size > 1e-4 ? { x: x / size, y: y / size, z: z / size } : null;
}

/** Measures the view of `spec` from `direction` (towards the camera). */
export function reportView(spec: FramingSpec, direction: Vec3): ViewReport {
  const c = unit(direction);
  const t = FRAMING_THRESHOLDS;
  let arrowFraction = 1;
  let pairShare = Number.POSITIVE_INFINITY;
  let traceFacing = 1;
  for (const pose of spec.poses) {
    const arrows = pose.arrows.filter((a) => length(a) > 1e-6).map(unit);
    for (const a of arrows)
      arrowFraction = Math.min(arrowFraction, length(sub(a, scale(c, dot(a, c)))));
    for (let i = 0; i < arrows.length; i++)
      for (let j = i + 1; j < arrows.length; j++) {
        const a = arrows[i] as Vec3;
        const b = arrows[j] as Vec3;
        const gamma = Math.acos(Math.min(1, Math.max(-1, dot(a, b))));
        if (gamma < (3 * Math.PI) / 180) continue;
        const pa = sub(a, scale(c, dot(a, c)));
        const pb = sub(b, scale(c, dot(b, c)));
        const angle = Math.acos(
          Math.min(1, Math.max(-1, dot(pa, pb) / (length(pa) * length(pb) || 1))),
        );
        pairShare = Math.min(pairShare, angle / Math.min(t.pairAngle, t.pairShare * gamma));
      }
    for (const trace of pose.traces) {
      const n = curveNormal(trace);
      if (n) traceFacing = Math.min(traceFacing, Math.abs(dot(n, c)));
    }
  }
  return { arrowFraction, pairShare: Math.min(pairShare, 10), traceFacing };
}

/** True when the view meets every threshold (with `slack`, e.g. 0.98, for rounding). */
export function meetsThresholds(r: ViewReport, slack = 1): boolean {
  const t = FRAMING_THRESHOLDS;
  return (
    r.arrowFraction >= t.arrowFraction * slack &&
    r.pairShare >= slack &&
    r.traceFacing >= t.traceFacing * slack
  );
}
