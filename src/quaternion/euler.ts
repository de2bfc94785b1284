/**
 * Euler angles in all 12 orders, intrinsic and extrinsic (DESIGN.md, item 14), and the
 * conversions to and from unit quaternions, with gimbal lock detected and reported.
 *
 * An order names three axes, such as 'ZYX'. The angles are listed in the same order as the
 * letters: angles[0] about the first letter, angles[1] about the second, angles[2] about the
 * third. Right-hand rule, radians.
 * - **Intrinsic** ('ZYX' = yaw, pitch, roll in aerospace; three.js's `Euler` orders): turn about
 *   the first axis, then about the second axis *as it now points*, then the third. The rotation
 *   is R = R₁(a₀) R₂(a₁) R₃(a₂), the quaternion q = q₁(a₀) q₂(a₁) q₃(a₂).
 * - **Extrinsic**: turn about the first axis of the fixed world frame, then the second, then
 *   the third, all fixed. R = R₃(a₂) R₂(a₁) R₁(a₀). Extrinsic 'abc' with angles (α, β, γ) is
 *   intrinsic 'cba' with angles (γ, β, α): the same rotation read backwards.
 * - **Tait–Bryan** orders use three different axes (XYZ, XZY, YXZ, YZX, ZXY, ZYX); **proper**
 *   (classical) orders repeat the first axis (XYX, XZX, YXY, YZY, ZXZ, ZYZ).
 *
 * Branches of quaternion → Euler: the first and third angles lie in (−180°, 180°]; the middle
 * angle in [−90°, 90°] for Tait–Bryan orders and in [0°, 180°] for proper ones. Every rotation
 * has exactly one such triple, except at **gimbal lock** (middle angle ±90° for Tait–Bryan,
 * 0° or 180° for proper orders), where the first and third axes line up and only their sum
 * or difference is determined. There the intrinsic third angle (the extrinsic first, which is
 * the same turn) is set to 0, as three.js does, and the result says so.
 *
 * The method reads the angles straight from the quaternion with atan2 (after Bernardes &
 * Viollet 2022, the method SciPy uses): a Tait–Bryan order i-j-k is the proper order i-j-i
 * of q times a quarter turn about j, so one formula serves all 12 orders. No acos or asin, so
 * the middle angle keeps its digits next to the lock.
 */
import { wrapAngle } from './angles';
import { mul, norm, type Quat, quat } from './quat';
import { GIMBAL_LOCK } from './tolerances';

export type TaitBryanOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';
export type ProperEulerOrder = 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';
export type EulerOrder = TaitBryanOrder | ProperEulerOrder;

export const TAIT_BRYAN_ORDERS: readonly TaitBryanOrder[] = Object.freeze([
  'XYZ',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'ZYX',
] as const);
export const PROPER_EULER_ORDERS: readonly ProperEulerOrder[] = Object.freeze([
  'XYX',
  'XZX',
  'YXY',
  'YZY',
  'ZXZ',
  'ZYZ',
] as const);
export const EULER_ORDERS: readonly EulerOrder[] = Object.freeze([
  ...TAIT_BRYAN_ORDERS,
  ...PROPER_EULER_ORDERS,
]);

/** Intrinsic: about the axes as they turn. Extrinsic: about the fixed world axes. */
export type EulerFrame = 'intrinsic' | 'extrinsic';

/** Three angles (radians), listed in the order of the letters of `order`. */
export interface EulerAngles {
  readonly order: EulerOrder;
  readonly frame: EulerFrame;
  readonly angles: readonly [number, number, number];
}

/** Euler angles read from a quaternion, with what happened at the lock. */
export interface EulerReading extends EulerAngles {
  /**
   * At gimbal lock, the index of the angle set to 0 by convention: 2 for intrinsic orders
   * (the last turn, about the moved axis), 0 for extrinsic ones (the first turn, about the
   * world axis), which is the same turn read the other way; null away from the lock.
   */
  readonly lockedAngle: 0 | 2 | null;
  /**
   * At gimbal lock, what the rotation still determines: a₀ + sign·a₂ = value (mod 2π), the
   * sum or the difference of the first and third angles (for ZYX at pitch +90°, yaw − roll).
   * Any a₀, a₂ with that sum or difference give the same rotation. Null away from the lock.
   */
  readonly lockedCombination: { readonly sign: 1 | -1; readonly value: number } | null;
  /** How far the middle angle is from its lock, in radians (0 at the lock). */
  readonly distanceToLock: number;
}

/** True for the six orders that repeat their first axis (ZXZ, …). */
export function isProperEuler(order: EulerOrder): order is ProperEulerOrder {
  return order[0] === order[2];
}

const AXIS_INDEX = { X: 0, Y: 1, Z: 2 } as const;
type AxisLetter = keyof typeof AXIS_INDEX;

function axisIndex(order: EulerOrder, position: 0 | 1 | 2): 0 | 1 | 2 {
  return AXIS_INDEX[order[position] as AxisLetter];
}

/** The quaternion cos(θ/2) + e sin(θ/2) of the turn by θ about the coordinate axis `axis`. */
function axisTurn(axis: 0 | 1 | 2, theta: number): Quat {
  const s = Math.sin(theta / 2);
  return quat(Math.cos(theta / 2), axis === 0 ? s : 0, axis === 1 ? s : 0, axis === 2 ? s : 0);
}

function reversed(order: EulerOrder): EulerOrder {
  return `${order[2]}${order[1]}${order[0]}` as EulerOrder;
}

/**
 * The unit quaternion of the Euler angles: intrinsic q₁(a₀) q₂(a₁) q₃(a₂), extrinsic
 * q₃(a₂) q₂(a₁) q₁(a₀). Any finite angles (they need not be in the ranges above).
 * @throws RangeError when an angle is not finite.
 */
export function fromEuler(e: EulerAngles): Quat {
  if (!e.angles.every(Number.isFinite)) {
    throw new RangeError(`Euler angles must be finite numbers, got [${e.angles.join(', ')}].`);
  }
  const turns = [0, 1, 2].map((k) =>
    axisTurn(axisIndex(e.order, k as 0 | 1 | 2), e.angles[k as 0 | 1 | 2]),
  ) as [Quat, Quat, Quat];
  return e.frame === 'intrinsic'
    ? mul(mul(turns[0], turns[1]), turns[2])
    : mul(mul(turns[2], turns[1]), turns[0]);
}

/** The component of q along the coordinate axis 0 (x), 1 (y) or 2 (z). */
function along(q: Quat, axis: 0 | 1 | 2): number {
  return axis === 0 ? q.x : axis === 1 ? q.y : q.z;
}

/**
 * The intrinsic angles of a (not necessarily unit) quaternion in an order. For proper i-j-i:
 * with ε = ±1 the parity of (i, j, k), k the third axis, q = q_i(α) q_j(β) q_i(γ) has
 * w = cos(β/2) cos((α+γ)/2), q_i = cos(β/2) sin((α+γ)/2), q_j = sin(β/2) cos((α−γ)/2),
 * ε q_k = sin(β/2) sin((α−γ)/2). Tait–Bryan i-j-k: q·q_j(−ε·90°) = q_i(α) q_j(β − ε·90°) q_i(γ),
 * so its angles are the proper ones of q·q_j(−ε·90°), with ε·90° added to the middle one.
 * Precondition: q is a unit quaternion.
 */
function intrinsicAngles(q: Quat, order: EulerOrder): EulerReading {
  const i = axisIndex(order, 0);
  const j = axisIndex(order, 1);
  const proper = isProperEuler(order);
  const k = (3 - i - j) as 0 | 1 | 2;
  // Parity of (i, j, k): +1 for the cyclic orders XYZ, YZX, ZXY, −1 for the others.
  const parity = (j - i + 3) % 3 === 1 ? 1 : -1;
  const qi = along(q, i);
  const qj = along(q, j);
  const qk = along(q, k);
  // For Tait–Bryan, q times (1 − ε e_j) (a quarter turn about j, unnormalised: only ratios count).
  const a = proper ? q.w : q.w + parity * qj;
  const b = proper ? qi : qi + qk;
  const c = proper ? qj : qj - parity * q.w;
  const d = parity * (proper ? qk : qk - qi);
  const middle = 2 * Math.atan2(Math.hypot(c, d), Math.hypot(a, b)); // β′ in [0, π]
  const halfSum = Math.atan2(b, a);
  const halfDifference = Math.atan2(d, c);
  const distanceToLock = Math.min(middle, Math.PI - middle);
  // A Tait–Bryan β = β′ + ε·90° must land in [−90°, 90°]. For ε = −1 it does; for ε = +1 take
  // the other proper branch (α′ + π, −β′, γ′ + π), which is the same rotation.
  const flip = !proper && parity === 1;
  const beta = proper ? middle : flip ? Math.PI / 2 - middle : middle - Math.PI / 2;
  if (distanceToLock < GIMBAL_LOCK) {
    // Only α + γ (at β′ = 0) or α − γ (at β′ = π) is defined, on either branch: γ = 0 puts
    // it all in α.
    const atZero = middle < Math.PI / 2;
    const first = wrapAngle(2 * (atZero ? halfSum : halfDifference));
    return reading(order, [first, beta, 0], distanceToLock, {
      sign: atZero ? 1 : -1,
      value: first,
    });
  }
  const shift = flip ? Math.PI : 0;
  const first = wrapAngle(halfSum + halfDifference + shift);
  const third = wrapAngle(halfSum - halfDifference + shift);
  return reading(order, [first, beta, third], distanceToLock, null);
}

function reading(
  order: EulerOrder,
  angles: readonly [number, number, number],
  distanceToLock: number,
  lockedCombination: EulerReading['lockedCombination'],
): EulerReading {
  const lockedAngle = lockedCombination ? 2 : null;
  return { order, frame: 'intrinsic', angles, lockedAngle, lockedCombination, distanceToLock };
}

/**
 * The Euler angles of q in an order and frame, in the ranges stated above (first and third in
 * (−π, π]; middle in [−π/2, π/2] for Tait–Bryan, [0, π] for proper orders). The sign of q does
 * not matter, nor does its size. At gimbal lock one angle is set to 0 (see `lockedAngle`) and
 * the rest still rebuild the rotation; the result is always finite.
 * @throws RangeError for the zero quaternion or one with a non-finite component.
 */
export function toEuler(q: Quat, order: EulerOrder, frame: EulerFrame): EulerReading {
  const n = norm(q);
  if (!(n > 0) || !Number.isFinite(n)) {
    throw new RangeError(
      `Cannot read Euler angles from (${q.w}, ${q.x}, ${q.y}, ${q.z}): it must be a finite non-zero quaternion.`,
    );
  }
  // Divide by the norm first, so that no sum of two components can overflow.
  const unit = quat(q.w / n, q.x / n, q.y / n, q.z / n);
  if (frame === 'intrinsic') return intrinsicAngles(unit, order);
  // Extrinsic abc is intrinsic cba read backwards: A₀ + s·A₂ = v becomes a₂ + s·a₀ = v.
  const read = intrinsicAngles(unit, reversed(order));
  const [a0, a1, a2] = read.angles;
  const locked = read.lockedCombination;
  return {
    order,
    frame,
    angles: [a2, a1, a0],
    lockedAngle: locked ? 0 : null,
    lockedCombination: locked && {
      sign: locked.sign,
      value: wrapAngle(locked.sign * locked.value),
    },
    distanceToLock: read.distanceToLock,
  };
}
