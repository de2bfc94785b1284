/**
 * Where to put the camera so that a picture can be seen (DESIGN.md, Architecture, "Views"): no
 * two main arrows drawn onto each other, none seen end-on, and every trace seen broadside rather
 * than edge-on. Pure and deterministic: the same picture always gets the same camera.
 *
 * Directions are scored on a fixed set spread over the sphere (a Fibonacci lattice, within the
 * elevations a z-up view allows), the best is refined by a pattern search, and the distance is
 * the least at which every point fits the lens. Each wish is a satisfaction in [0, 1] that is ½
 * at its threshold: a view that meets every threshold wins over any that does not, and among
 * such views the one with the most margin, nearest the preferred direction, is taken.
 */
import { add, cross, dot, length, scale, type Vec3, vec3 } from './vec3';

/** One picture: its main arrows (from the origin) and its traces, in the scene's coordinates. */
export interface FramingPose {
  /** Vectors from the origin; zero ones have no direction and are skipped. */
  readonly arrows: readonly Vec3[];
  /** Curves as sampled points (e.g. the ellipse the product runs on over a whole turn). */
  readonly traces: readonly (readonly Vec3[])[];
}

export interface FramingSpec {
  /** The pictures one camera must show: usually one; the steps of a chapter when it has them. */
  readonly poses: readonly FramingPose[];
  /** Further points that must be in view (the ends of the axes); none of them is scored. */
  readonly extent: readonly Vec3[];
  /** The direction towards the camera when the geometry leaves the choice free. */
  readonly preferred: Vec3;
}

/** What the camera sees: tangents of its half fields of view, the distances it may take. */
export interface FramingLens {
  readonly tanHalfHeight: number;
  readonly tanHalfWidth: number;
  readonly minDistance: number;
  readonly maxDistance: number;
  /** How much room to leave round the points (labels reach past them): 1.15 is 15%. */
  readonly margin: number;
}

export interface CameraPlacement {
  /** Unit vector from the origin towards the camera. */
  readonly direction: Vec3;
  readonly distance: number;
  /** direction × distance: the camera looks from here at the origin, z up. */
  readonly position: Vec3;
}

/** The thresholds a view meets whenever the picture allows it (satisfaction ½ each). */
export const FRAMING_THRESHOLDS = {
  /** The least fraction of its length an arrow keeps on screen. */
  arrowFraction: 0.35,
  /** The least screen angle between two arrows, radians (15°)… */
  pairAngle: (15 * Math.PI) / 180,
  /** …or this fraction of their angle in space, when that is smaller. */
  pairShare: 0.7,
  /** The least |cos| between a trace's plane normal and the line of sight. */
  traceFacing: 0.35,
} as const;

/** Arrows closer than this in space (radians) are parallel: no view can part them. */
const PARALLEL = (2 * Math.PI) / 180;
/** Shorter than this an arrow is a point (q = ±1, p = ±1). */
const POINT = 1e-6;
/**
 * The elevations a z-up orbit looks from comfortably, radians. From below 15° the (x, y) plane
 * closes to a line and the figure loses its depth, so the view keeps above it.
 */
/** The elevations a framed camera may take (radians): never from below, never from straight above. */
export const MIN_ELEVATION = (15 * Math.PI) / 180;
export const MAX_ELEVATION = (70 * Math.PI) / 180;
const CANDIDATES = 480;
const Z = vec3(0, 0, 1);

const clamp01 = (x: number) => Math.min(1, Math.max(0, x));
const unit = (v: Vec3) => scale(v, 1 / length(v));

/** The plane normal of a curve about the origin (its vector area), or null if it has none. */
function traceNormal(points: readonly Vec3[]): Vec3 | null {
  let area = vec3(0, 0, 0);
  let reach = 0;
  for (let i = 0; i < points.length; i++) {
    const a = points[i] as Vec3;
    const b = points[(i + 1) % points.length] as Vec3;
    area = add(area, cross(a, b));
    reach = Math.max(reach, length(a));
  }
  const size = length(area);
  return size > 1e-6 * Math.max(reach * reach, 1e-12) * points.length && size > 1e-12
    ? scale(area, 1 / size)
    : null;
}

interface Prepared {
  /** Unit arrows, and the pairs to part with the angle each must reach on screen. */
  readonly arrows: readonly Vec3[];
  readonly pairs: readonly (readonly [Vec3, Vec3, number])[];
  readonly normals: readonly Vec3[];
}

function prepare(pose: FramingPose): Prepared {
  const arrows = pose.arrows.filter((a) => length(a) > POINT).map(unit);
  const pairs: [Vec3, Vec3, number][] = [];
  for (let i = 0; i < arrows.length; i++)
    for (let j = i + 1; j < arrows.length; j++) {
      const a = arrows[i] as Vec3;
      const b = arrows[j] as Vec3;
      const gamma = Math.acos(Math.min(1, Math.max(-1, dot(a, b))));
      if (gamma < PARALLEL) continue;
      const { pairAngle, pairShare } = FRAMING_THRESHOLDS;
      pairs.push([a, b, Math.min(pairAngle, pairShare * gamma)]);
    }
  const normals = pose.traces.map(traceNormal).filter((n): n is Vec3 => n !== null);
  return { arrows, pairs, normals };
}

/**
 * Every wish's satisfaction for the view from c: ½ at its threshold, 1 at twice it. The hot
 * loop of the search (hundreds of directions): plain numbers, nothing allocated.
 */
function satisfactions(c: Vec3, poses: readonly Prepared[], out: number[]): void {
  out.length = 0;
  const t = FRAMING_THRESHOLDS;
  for (const pose of poses) {
    for (const a of pose.arrows) {
      const along = dot(a, c);
      out.push(clamp01(Math.sqrt(Math.max(0, 1 - along * along)) / (2 * t.arrowFraction)));
    }
    for (const [a, b, needed] of pose.pairs) {
      // The parts of a and b across the line of sight, and the angle between them.
      const ka = dot(a, c);
      const kb = dot(b, c);
      const ax = a.x - ka * c.x;
      const ay = a.y - ka * c.y;
      const az = a.z - ka * c.z;
      const bx = b.x - kb * c.x;
      const by = b.y - kb * c.y;
      const bz = b.z - kb * c.z;
      const la = Math.hypot(ax, ay, az);
      const lb = Math.hypot(bx, by, bz);
      const cos = (ax * bx + ay * by + az * bz) / (la * lb);
      const angle = la > 1e-9 && lb > 1e-9 ? Math.acos(Math.min(1, Math.max(-1, cos))) : 0;
      out.push(clamp01(angle / (2 * needed)));
    }
    for (const n of pose.normals) out.push(clamp01(Math.abs(dot(n, c)) / (2 * t.traceFacing)));
  }
}

/** A z-up view is most at ease a little above the figure. */
function elevationEase(c: Vec3): number {
  const e = Math.asin(Math.min(1, Math.max(-1, c.z)));
  const deg = (e * 180) / Math.PI;
  if (deg < 20) return clamp01(1 - (20 - deg) / 20);
  if (deg > 45) return clamp01(1 - (deg - 45) / 60);
  return 1;
}

interface Score {
  /** The least satisfaction (1 when there are no wishes). */
  readonly worst: number;
  /** What ranks views that meet every threshold alike. */
  readonly value: number;
}

const scratch: number[] = [];

function scoreOf(c: Vec3, poses: readonly Prepared[], preferred: Vec3): Score {
  satisfactions(c, poses, scratch);
  let worst = 1;
  let sum = 0;
  for (const s of scratch) {
    worst = Math.min(worst, s);
    sum += s;
  }
  const mean = scratch.length > 0 ? sum / scratch.length : 1;
  const nearPreferred = (dot(c, preferred) + 1) / 2;
  return { worst, value: worst + 0.5 * mean + 0.6 * nearPreferred + 0.3 * elevationEase(c) };
}

/** True when a is the better view: meeting every threshold first, then by value. */
function better(a: Score, b: Score): boolean {
  const aMeets = a.worst >= 0.5;
  const bMeets = b.worst >= 0.5;
  if (aMeets !== bMeets) return aMeets;
  if (!aMeets && Math.abs(a.worst - b.worst) > 1e-9) return a.worst > b.worst;
  return a.value > b.value + 1e-12;
}

function fromAngles(azimuth: number, elevation: number): Vec3 {
  const e = Math.min(MAX_ELEVATION, Math.max(MIN_ELEVATION, elevation));
  return vec3(Math.cos(e) * Math.cos(azimuth), Math.cos(e) * Math.sin(azimuth), Math.sin(e));
}

/** The fixed candidate directions: a Fibonacci lattice, kept to the comfortable elevations. */
const LATTICE: readonly { azimuth: number; elevation: number }[] = (() => {
  const golden = Math.PI * (3 - Math.sqrt(5));
  const out: { azimuth: number; elevation: number }[] = [];
  for (let i = 0; i < CANDIDATES; i++) {
    const z = 1 - (2 * (i + 0.5)) / CANDIDATES;
    const elevation = Math.asin(z);
    if (elevation < MIN_ELEVATION || elevation > MAX_ELEVATION) continue;
    out.push({ azimuth: (i * golden) % (2 * Math.PI), elevation });
  }
  return out;
})();

/** The direction the view is best seen from (unit, towards the camera). */
export function framingDirection(spec: FramingSpec): Vec3 {
  const poses = spec.poses.map(prepare);
  const preferred = length(spec.preferred) > POINT ? unit(spec.preferred) : vec3(1, -1, 0.6);
  const start = {
    azimuth: Math.atan2(preferred.y, preferred.x),
    elevation: Math.asin(Math.min(1, Math.max(-1, preferred.z))),
  };
  // The preferred direction itself is a candidate, so a picture that leaves the choice free
  // keeps exactly the default look.
  let best = start;
  let bestScore = scoreOf(fromAngles(start.azimuth, start.elevation), poses, preferred);
  for (const candidate of LATTICE) {
    const score = scoreOf(fromAngles(candidate.azimuth, candidate.elevation), poses, preferred);
    if (better(score, bestScore)) {
      best = candidate;
      bestScore = score;
    }
  }
  for (let step = (3 * Math.PI) / 180; step > (0.2 * Math.PI) / 180; step /= 2) {
    for (let moved = true, rounds = 0; moved && rounds < 20; rounds++) {
      moved = false;
      for (const [da, de] of [
        [step, 0],
        [-step, 0],
        [0, step],
        [0, -step],
      ] as const) {
        const next = {
          azimuth: best.azimuth + da,
          elevation: Math.min(MAX_ELEVATION, Math.max(MIN_ELEVATION, best.elevation + de)),
        };
        const score = scoreOf(fromAngles(next.azimuth, next.elevation), poses, preferred);
        if (better(score, bestScore)) {
          best = next;
          bestScore = score;
          moved = true;
        }
      }
    }
  }
  return fromAngles(best.azimuth, best.elevation);
}

/** Every point that must be in view: the arrows' tips, the traces and the extent. */
function pointsOf(spec: FramingSpec): Vec3[] {
  return [...spec.extent, ...spec.poses.flatMap((pose) => [...pose.arrows, ...pose.traces.flat()])];
}

/**
 * The least distance along `direction` at which every point is inside the lens (with its
 * margin), within the lens's distance bounds. Perspective: a point nearer the camera needs more.
 */
export function framingDistance(
  direction: Vec3,
  points: readonly Vec3[],
  lens: FramingLens,
): number {
  const c = unit(direction);
  const side = length(cross(Z, c)) > 1e-6 ? unit(cross(Z, c)) : vec3(1, 0, 0);
  const up = cross(c, side);
  let needed = lens.minDistance;
  for (const p of points) {
    const depth = dot(p, c);
    const v = (Math.abs(dot(p, up)) * lens.margin) / lens.tanHalfHeight;
    const h = (Math.abs(dot(p, side)) * lens.margin) / lens.tanHalfWidth;
    needed = Math.max(needed, depth + v, depth + h);
  }
  return Math.min(lens.maxDistance, needed);
}

/**
 * The camera for a picture: the direction it is best seen from (see the file's comment), at
 * the least distance that fits every point of it. Non-finite points are ignored.
 */
export function frameView(spec: FramingSpec, lens: FramingLens): CameraPlacement {
  const finite = (v: Vec3) => Number.isFinite(v.x) && Number.isFinite(v.y) && Number.isFinite(v.z);
  const clean: FramingSpec = {
    poses: spec.poses.map((pose) => ({
      arrows: pose.arrows.filter(finite),
      traces: pose.traces.map((trace) => trace.filter(finite)),
    })),
    extent: spec.extent.filter(finite),
    preferred: finite(spec.preferred) ? spec.preferred : vec3(0, 0, 0),
  };
  const direction = framingDirection(clean);
  const distance = framingDistance(direction, pointsOf(clean), lens);
  return { direction, distance, position: scale(direction, distance) };
}
