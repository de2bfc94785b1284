/**
 * The Euler chapter's own choices: the order of the three axes, whether the turns are made
 * about the moving axes (intrinsic) or the fixed world axes (extrinsic), and the three angles,
 * listed in the order of the letters (src/quaternion/euler.ts). All five go in the link. While
 * the middle angle plays through the lock, the playhead's sweep (state/playhead.ts) lays its
 * place in the sweep over `sweep`; at rest `sweep` is null and the middle angle is `a1`.
 */
import {
  degToRad,
  EULER_ORDERS,
  type EulerFrame,
  type EulerOrder,
  isProperEuler,
  wrapAngle,
} from '../../quaternion';
import { formatAngle, mapReading, readAngle, readChoice } from '../../state/params';
import { defineSlice } from '../../state/slices';

export const EULER_FRAMES: readonly EulerFrame[] = ['intrinsic', 'extrinsic'];
/** The orders named first: aerospace yaw–pitch–roll, three.js's default, the classical one. */
export const MAIN_ORDERS: readonly EulerOrder[] = ['ZYX', 'XYZ', 'ZXZ'];
/** The other nine, offered after them. */
export const OTHER_ORDERS: readonly EulerOrder[] = EULER_ORDERS.filter(
  (o) => !MAIN_ORDERS.includes(o),
);

export interface EulerSlice {
  readonly order: EulerOrder;
  readonly frame: EulerFrame;
  /** The angles in radians, in (−π, π], listed in the order of the letters. */
  readonly a0: number;
  readonly a1: number;
  readonly a2: number;
  /** Where a running sweep of the middle angle is, in [0, 1]; null at rest. */
  readonly sweep: number | null;
}

export const DEFAULT_ANGLES = [degToRad(30), degToRad(40), degToRad(20)] as const;

export const eulerState = defineSlice<EulerSlice>('euler', {
  defaults: {
    order: 'ZYX',
    frame: 'intrinsic',
    a0: DEFAULT_ANGLES[0],
    a1: DEFAULT_ANGLES[1],
    a2: DEFAULT_ANGLES[2],
    sweep: null,
  },
  clamp: (s) => ({
    order: (EULER_ORDERS as readonly string[]).includes(s.order) ? s.order : 'ZYX',
    frame: (EULER_FRAMES as readonly string[]).includes(s.frame) ? s.frame : 'intrinsic',
    a0: angleOr(s.a0, DEFAULT_ANGLES[0]),
    a1: angleOr(s.a1, DEFAULT_ANGLES[1]),
    a2: angleOr(s.a2, DEFAULT_ANGLES[2]),
    sweep: typeof s.sweep === 'number' && s.sweep >= 0 && s.sweep <= 1 ? s.sweep : null,
  }),
  params: [
    {
      name: 'eorder',
      read: (raw) =>
        mapReading(readChoice(EULER_ORDERS, raw.toUpperCase()), (order) => ({ order })),
      write: (s) => (s.order === 'ZYX' ? undefined : s.order),
    },
    {
      name: 'eframe',
      read: (raw) => mapReading(readChoice(EULER_FRAMES, raw), (frame) => ({ frame })),
      write: (s) => (s.frame === 'intrinsic' ? undefined : s.frame),
    },
    angleParam('ea', 'a0', 0),
    angleParam('eb', 'a1', 1),
    angleParam('ec', 'a2', 2),
  ],
});

function angleOr(a: unknown, fallback: number): number {
  return typeof a === 'number' && Number.isFinite(a) ? wrapAngle(a) : fallback;
}

/** One angle in degrees (any size, reduced exactly), written with up to 4 decimals. */
function angleParam(name: string, key: 'a0' | 'a1' | 'a2', index: 0 | 1 | 2) {
  return {
    name,
    read: (raw: string) => mapReading(readAngle(raw), (a) => ({ [key]: a }) as Partial<EulerSlice>),
    write: (s: EulerSlice) =>
      s[key] === DEFAULT_ANGLES[index] ? undefined : formatAngle(s[key], 4),
  };
}

export function useEuler<T>(select: (s: EulerSlice) => T): T {
  return eulerState.use(select);
}

export function setOrder(order: EulerOrder): void {
  eulerState.patch({ order });
}

export function setFrame(frame: EulerFrame): void {
  eulerState.patch({ frame });
}

/** Sets one angle; a value that is not a number changes nothing. */
export function setAngle(index: 0 | 1 | 2, rad: number): void {
  if (!Number.isFinite(rad)) return;
  eulerState.patch(index === 0 ? { a0: rad } : index === 1 ? { a1: rad } : { a2: rad });
}

/** The angle of the middle turn at which the order locks (and the other one, its mirror). */
export function lockAngle(order: EulerOrder): number {
  return isProperEuler(order) ? 0 : Math.PI / 2;
}

/** How far the sweep runs each side of the lock. */
export const SWEEP_HALF_WIDTH = degToRad(60);

/** The middle angle at a place t ∈ [0, 1] of the sweep: the lock at t = ½. */
export function sweptMiddle(order: EulerOrder, t: number): number {
  return lockAngle(order) + (2 * t - 1) * SWEEP_HALF_WIDTH;
}

/** The place in the sweep nearest a middle angle, where a sweep starting there begins. */
export function sweepPlace(order: EulerOrder, middle: number): number {
  const t = (wrapAngle(middle - lockAngle(order)) / SWEEP_HALF_WIDTH + 1) / 2;
  return Math.min(1, Math.max(0, t));
}

/** The slice's three angles as they are now (the sweep's middle angle while it runs). */
export function anglesOf(s: EulerSlice): readonly [number, number, number] {
  return [s.a0, s.sweep === null ? s.a1 : sweptMiddle(s.order, s.sweep), s.a2];
}
