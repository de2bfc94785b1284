/**
 * A path of rotations drawn in the ball of rotations (DESIGN.md, item 12): the rotation by
 * α ∈ [0, π] about n is the point (α/π) n (the core's rotationBallPoint). Where the path's
 * rotation angle passes 180°, its point leaves the ball through the surface and comes back in
 * at the opposite point, which is the same rotation: the path is cut there into pieces, and
 * each jump is kept as the pair of opposite surface points.
 */
import { type Quat, rotationBallPoint, type Vec3, vec3 } from '../quaternion';

export interface BallPath {
  /** Continuous pieces of the path, each as points of the ball. */
  readonly pieces: readonly (readonly Vec3[])[];
  /** Each jump: where the path leaves the surface and the opposite point where it comes back. */
  readonly jumps: readonly (readonly [Vec3, Vec3])[];
}

/** Halvings of the sample interval to find where the angle passes 180°. */
const REFINE = 30;

const side = (q: Quat) => (q.w < 0 ? -1 : 1);

/** The surface point of q (w = 0 to rounding) on the side of the sign `s`. */
function surfacePoint(q: Quat, s: number): Vec3 {
  const r = Math.hypot(q.x, q.y, q.z) || 1;
  return vec3((s * q.x) / r, (s * q.y) / r, (s * q.z) / r);
}

/**
 * The path t ↦ f(t), t from t0 to t1, sampled at `samples` + 1 evenly spaced times, in the ball
 * of rotations. A sign change of the scalar part between two samples is a pass through 180°:
 * found by bisection, it ends one piece on the surface and starts the next at the opposite
 * point. Precondition: f gives unit quaternions and samples ≥ 1.
 */
export function ballPath(
  f: (t: number) => Quat,
  t0: number,
  t1: number,
  samples: number,
): BallPath {
  const pieces: Vec3[][] = [];
  const jumps: (readonly [Vec3, Vec3])[] = [];
  let piece: Vec3[] = [];
  let previous = f(t0);
  let previousT = t0;
  piece.push(rotationBallPoint(previous));
  for (let i = 1; i <= samples; i++) {
    const t = t0 + ((t1 - t0) * i) / samples;
    const q = f(t);
    if (side(q) !== side(previous)) {
      let [a, b] = [previousT, t];
      for (let k = 0; k < REFINE; k++) {
        const mid = (a + b) / 2;
        if (side(f(mid)) === side(previous)) a = mid;
        else b = mid;
      }
      const crossing = f((a + b) / 2);
      // Leaving on the side where the scalar part was ≥ 0 before the pass.
      const out = surfacePoint(crossing, side(previous));
      const back = vec3(-out.x, -out.y, -out.z);
      piece.push(out);
      pieces.push(piece);
      jumps.push([out, back]);
      piece = [back];
    }
    piece.push(rotationBallPoint(q));
    previous = q;
    previousT = t;
  }
  pieces.push(piece);
  return { pieces, jumps };
}

/** Writes the points into `out` (as many as fit, xyz triplets) and returns how many it wrote. */
export function writePoints(out: Float32Array, points: readonly Vec3[]): number {
  const count = Math.min(points.length, out.length / 3);
  for (let i = 0; i < count; i++) {
    const p = points[i];
    if (!p) break;
    out[3 * i] = p.x;
    out[3 * i + 1] = p.y;
    out[3 * i + 2] = p.z;
  }
  return count;
}
