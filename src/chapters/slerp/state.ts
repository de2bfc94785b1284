/**
 * The slerp chapter's own choices: the two orientations q₀ = cos φ₀ + n₀ sin φ₀ and
 * q₁ = cos φ₁ + n₁ sin φ₁, the picture (the ball of rotations, the 3-sphere or the die), which
 * way of interpolating the die follows, and which end dragging the die turns. The time t of the
 * interpolation is the page's φ, played: t = |φ|/180°, so that playing φ runs t from 0 to 1 and
 * back at a constant pace.
 */
import {
  degToRad,
  fromPolar,
  normalizeVec3,
  type Quat,
  toPolar,
  type Vec3,
  vec3,
  wrapAngle,
} from '../../quaternion';
import {
  formatAngle,
  formatAxis,
  mapReading,
  readAngle,
  readAxis,
  readChoice,
} from '../../state/params';
import { defineSlice } from '../../state/slices';
import { setPhi, setPlaying } from '../../state/store';

export const SLERP_VIEWS = ['ball', 'sphere', 'die'] as const;
export type SlerpViewId = (typeof SLERP_VIEWS)[number];
export const SLERP_METHODS = ['short', 'long', 'nlerp', 'euler'] as const;
export type SlerpMethod = (typeof SLERP_METHODS)[number];
export const DRAG_ENDS = ['q0', 'q1'] as const;
export type DragEnd = (typeof DRAG_ENDS)[number];

export interface SlerpSlice {
  readonly view: SlerpViewId;
  /** The way the die follows from q₀ to q₁. */
  readonly follow: SlerpMethod;
  /** The end that dragging the die turns. */
  readonly drag: DragEnd;
  readonly n0: Vec3;
  readonly phi0: number;
  readonly n1: Vec3;
  readonly phi1: number;
}

export const DEFAULT_N0: Vec3 = vec3(0, 0, 1);
export const DEFAULT_PHI0 = degToRad(15);
export const DEFAULT_N1: Vec3 = normalizeVec3(vec3(1, 1, 0.4), 'axis');
export const DEFAULT_PHI1 = degToRad(70);

const unitOr = (v: Vec3, fallback: Vec3) => {
  const r = Math.hypot(v.x, v.y, v.z);
  return Number.isFinite(r) && r > 1e-12 ? vec3(v.x / r, v.y / r, v.z / r) : fallback;
};
const angleOr = (a: number, fallback: number) => (Number.isFinite(a) ? wrapAngle(a) : fallback);
const sameAxis = (a: Vec3, b: Vec3) => a.x === b.x && a.y === b.y && a.z === b.z;

export const slerpState = defineSlice<SlerpSlice>('slerp', {
  defaults: {
    view: 'ball',
    follow: 'short',
    drag: 'q1',
    n0: DEFAULT_N0,
    phi0: DEFAULT_PHI0,
    n1: DEFAULT_N1,
    phi1: DEFAULT_PHI1,
  },
  clamp: (s) => ({
    view: (SLERP_VIEWS as readonly string[]).includes(s.view) ? s.view : 'ball',
    follow: (SLERP_METHODS as readonly string[]).includes(s.follow) ? s.follow : 'short',
    drag: (DRAG_ENDS as readonly string[]).includes(s.drag) ? s.drag : 'q1',
    n0: unitOr(s.n0, DEFAULT_N0),
    phi0: angleOr(s.phi0, DEFAULT_PHI0),
    n1: unitOr(s.n1, DEFAULT_N1),
    phi1: angleOr(s.phi1, DEFAULT_PHI1),
  }),
  params: [
    {
      name: 'sview',
      read: (raw) => mapReading(readChoice(SLERP_VIEWS, raw), (view) => ({ view })),
      write: (s) => (s.view === 'ball' ? undefined : s.view),
    },
    {
      name: 'follow',
      read: (raw) => mapReading(readChoice(SLERP_METHODS, raw), (follow) => ({ follow })),
      write: (s) => (s.follow === 'short' ? undefined : s.follow),
    },
    {
      name: 'drag',
      read: (raw) => mapReading(readChoice(DRAG_ENDS, raw), (drag) => ({ drag })),
      write: (s) => (s.drag === 'q1' ? undefined : s.drag),
    },
    {
      name: 'n0',
      read: (raw) => mapReading(readAxis(raw), (n0) => ({ n0 })),
      write: (s) => (sameAxis(s.n0, DEFAULT_N0) ? undefined : formatAxis(s.n0)),
    },
    {
      name: 'phi0',
      read: (raw) => mapReading(readAngle(raw), (phi0) => ({ phi0 })),
      write: (s) => (s.phi0 === DEFAULT_PHI0 ? undefined : formatAngle(s.phi0, 4)),
    },
    {
      name: 'n1',
      read: (raw) => mapReading(readAxis(raw), (n1) => ({ n1 })),
      write: (s) => (sameAxis(s.n1, DEFAULT_N1) ? undefined : formatAxis(s.n1)),
    },
    {
      name: 'phi1',
      read: (raw) => mapReading(readAngle(raw), (phi1) => ({ phi1 })),
      write: (s) => (s.phi1 === DEFAULT_PHI1 ? undefined : formatAngle(s.phi1, 4)),
    },
  ],
});

export function useSlerp<T>(select: (s: SlerpSlice) => T): T {
  return slerpState.use(select);
}

export function setSlerpView(view: SlerpViewId): void {
  slerpState.patch({ view });
}

export function setFollow(follow: SlerpMethod): void {
  slerpState.patch({ follow });
}

export function setDragEnd(drag: DragEnd): void {
  slerpState.patch({ drag });
}

/**
 * Sets an end to the unit quaternion q, as its axis and quaternion angle. The axis keeps the side
 * of the end's present one (n, φ and −n, −φ are the same q), so the sliders do not jump; where
 * q = ±1 has no axis, the present one is kept.
 */
export function setEnd(end: 0 | 1, q: Quat): void {
  const s = slerpState.get();
  const present = end === 0 ? s.n0 : s.n1;
  const { axis, phi } = toPolar(q);
  if (!Number.isFinite(phi)) return;
  const r = Math.hypot(q.x, q.y, q.z);
  const flip = axis.x * present.x + axis.y * present.y + axis.z * present.z < 0;
  const n = r < 1e-12 ? present : flip ? vec3(-axis.x, -axis.y, -axis.z) : axis;
  const angle = wrapAngle(r >= 1e-12 && flip ? -phi : phi);
  slerpState.patch(end === 0 ? { n0: n, phi0: angle } : { n1: n, phi1: angle });
}

/**
 * A drag on the die begins: playback pauses and t goes to the end that the drag turns (0 for
 * q₀, 1 for q₁), so the die shows it. Returns that end's orientation, where the drag starts.
 */
export function beginEndDrag(): Quat {
  const s = slerpState.get();
  setPlaying('phi', false);
  setPhi(s.drag === 'q0' ? 0 : Math.PI);
  return s.drag === 'q0' ? fromPolar(s.n0, s.phi0) : fromPolar(s.n1, s.phi1);
}

/** Sets an end's axis (a unit vector; AxisControl refuses a zero one before it comes here). */
export function setEndAxis(end: 0 | 1, axis: Vec3): void {
  slerpState.patch(end === 0 ? { n0: axis } : { n1: axis });
}

/** Sets an end's quaternion angle; a value that is not a number changes nothing. */
export function setEndAngle(end: 0 | 1, phi: number): void {
  if (!Number.isFinite(phi)) return;
  slerpState.patch(end === 0 ? { phi0: phi } : { phi1: phi });
}
