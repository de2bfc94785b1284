/**
 * What the Euler chapter shows, from the core only (DESIGN.md, item 14): the orientation built
 * from three angles in an order, as three nested gimbal rings, and the same orientation read
 * back as Euler angles in this order and in others, with the lock reported.
 *
 * The rings, outer to inner, make the three turns in the sequence that composes them: for an
 * intrinsic order a-b-c the outer ring turns by a₀ about a, the middle one, carried by it, by a₁
 * about b as it now points, the inner one by a₂ about c, and the object sits in the inner ring:
 * q = q_a(a₀) q_b(a₁) q_c(a₂). An extrinsic a-b-c is the intrinsic c-b-a read backwards, so its
 * outer ring turns about c by a₂ and its inner one about a by a₀. Each ring is drawn square to
 * the axis it turns about, so the axes of the outer and the inner ring line up exactly when the
 * two rings are coplanar: at the lock of the middle angle (±90° for Tait–Bryan, 0° or 180° for
 * proper orders).
 */
import {
  type EulerFrame,
  type EulerOrder,
  type EulerReading,
  fromEuler,
  GIMBAL_LOCK,
  isProperEuler,
  mul,
  type Quat,
  quat,
  rotate,
  toEuler,
  type Vec3,
  vec3,
} from '../../quaternion';
import { dieModel, type SolidModel } from '../../scene/solidModel';
import { anglesOf, type EulerSlice, MAIN_ORDERS } from './state';

export type AxisLetter = 'X' | 'Y' | 'Z';

const UNIT: Readonly<Record<AxisLetter, Vec3>> = {
  X: vec3(1, 0, 0),
  Y: vec3(0, 1, 0),
  Z: vec3(0, 0, 1),
};
/** A direction square to each axis, where the ring's marker sits before it turns. */
const MARK: Readonly<Record<AxisLetter, Vec3>> = {
  X: vec3(0, 1, 0),
  Y: vec3(0, 0, 1),
  Z: vec3(1, 0, 0),
};
const H = Math.SQRT1_2;
/** The turn that lays a ring drawn in the xy-plane (normal z) square to each axis. */
const LAY: Readonly<Record<AxisLetter, Quat>> = {
  X: quat(H, 0, H, 0),
  Y: quat(H, -H, 0, 0),
  Z: quat(1, 0, 0, 0),
};

/** The radii of the rings, outer to inner: the die (half side 0.5) fits inside the inner one. */
export const RING_RADII = [1.55, 1.3, 1.05] as const;

export interface GimbalRing {
  readonly letter: AxisLetter;
  /** Which of the three angles (in the order of the letters) turns this ring. */
  readonly angleIndex: 0 | 1 | 2;
  /** The ring's own orientation: the turns of the rings outside it and its own. */
  readonly frame: Quat;
  /** The axis it turns about, in the world: the ring's normal. */
  readonly normal: Vec3;
  /** The turn that draws a ring of the xy-plane in its place (frame · lay). */
  readonly pose: Quat;
  /** Where its marker is: the point of the ring that shows how far it has turned. */
  readonly marker: Vec3;
  readonly radius: number;
}

export interface OrderReading {
  readonly order: EulerOrder;
  readonly frame: EulerFrame;
  readonly reading: EulerReading;
}

export interface EulerModel {
  readonly order: EulerOrder;
  readonly frame: EulerFrame;
  /** The angles as set, radians, in the order of the letters. */
  readonly angles: readonly [number, number, number];
  /** The orientation they make: the object in the inner ring is turned by it. */
  readonly rotation: Quat;
  /** Outer, middle, inner. */
  readonly rings: readonly [GimbalRing, GimbalRing, GimbalRing];
  /** How far the middle angle is from the nearest lock, radians in [0, π/2]. */
  readonly distanceToLock: number;
  /** At the lock: the outer and the inner ring are coplanar, their axes one line. */
  readonly locked: boolean;
  /** Within NEAR_LOCK of it: the angles read back swing widely for small turns. */
  readonly near: boolean;
  /** The orientation read back as angles in this order and frame, in euler.ts's branches. */
  readonly reading: EulerReading;
  /** The same orientation in the main orders and the current one, both frames. */
  readonly others: readonly OrderReading[];
}

/** Within this of the lock the chapter says the rings are close to lining up. */
export const NEAR_LOCK = (10 * Math.PI) / 180;

const axisTurn = (letter: AxisLetter, theta: number): Quat => {
  const s = Math.sin(theta / 2);
  const u = UNIT[letter];
  return quat(Math.cos(theta / 2), u.x * s, u.y * s, u.z * s);
};

/** The letters and angle indices of the rings, outer to inner. */
export function ringSequence(
  order: EulerOrder,
  frame: EulerFrame,
): readonly [
  readonly [AxisLetter, 0 | 1 | 2],
  readonly [AxisLetter, 0 | 1 | 2],
  readonly [AxisLetter, 0 | 1 | 2],
] {
  const [a, b, c] = order as unknown as readonly [AxisLetter, AxisLetter, AxisLetter];
  return frame === 'intrinsic'
    ? [
        [a, 0],
        [b, 1],
        [c, 2],
      ]
    : [
        [c, 2],
        [b, 1],
        [a, 0],
      ];
}

/** The three rings for the angles, outer to inner; the inner ring's frame is the orientation. */
export function gimbalRings(
  order: EulerOrder,
  frame: EulerFrame,
  angles: readonly [number, number, number],
): readonly [GimbalRing, GimbalRing, GimbalRing] {
  let outside: Quat = quat(1, 0, 0, 0);
  const rings = ringSequence(order, frame).map(([letter, angleIndex], k) => {
    // The axis this ring turns about is carried by the rings outside it.
    const normal = rotate(outside, UNIT[letter]);
    const own = mul(outside, axisTurn(letter, angles[angleIndex]));
    outside = own;
    const radius = RING_RADII[k] as number;
    const m = rotate(own, MARK[letter]);
    return {
      letter,
      angleIndex,
      frame: own,
      normal,
      pose: mul(own, LAY[letter]),
      marker: vec3(m.x * radius, m.y * radius, m.z * radius),
      radius,
    };
  });
  return rings as unknown as readonly [GimbalRing, GimbalRing, GimbalRing];
}

/** How far a middle angle is from the order's nearest lock, radians in [0, π/2]. */
export function lockDistance(order: EulerOrder, middle: number): number {
  // The angle's size on the circle, in [0, π].
  const size = Math.abs(Math.atan2(Math.sin(middle), Math.cos(middle)));
  return isProperEuler(order) ? Math.min(size, Math.PI - size) : Math.abs(size - Math.PI / 2);
}

let cache: { slice: EulerSlice; model: EulerModel } | null = null;

/** The chapter's model for the slice (the same object for the same slice). */
export function eulerModel(slice: EulerSlice): EulerModel {
  if (cache?.slice === slice) return cache.model;
  const { order, frame } = slice;
  const angles = anglesOf(slice) as [number, number, number];
  const rotation = fromEuler({ order, frame, angles });
  const distanceToLock = lockDistance(order, angles[1]);
  const orders = MAIN_ORDERS.includes(order) ? MAIN_ORDERS : [...MAIN_ORDERS, order];
  const model: EulerModel = {
    order,
    frame,
    angles,
    rotation,
    rings: gimbalRings(order, frame, angles),
    distanceToLock,
    locked: distanceToLock < GIMBAL_LOCK,
    near: distanceToLock < NEAR_LOCK,
    reading: toEuler(rotation, order, frame),
    others: orders.flatMap((o) =>
      (['intrinsic', 'extrinsic'] as const).map((f) => ({
        order: o,
        frame: f,
        reading: toEuler(rotation, o, f),
      })),
    ),
  };
  cache = { slice, model };
  return model;
}

export const DIE: SolidModel = dieModel(0.45);
