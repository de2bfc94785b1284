/**
 * One rotation in every form the converter shows: the quaternion in both component orders and
 * with both signs, axis and angle, the 3×3 matrix, and the Euler angles in all 12 orders, each
 * intrinsic and extrinsic.
 */
import { radToDeg } from './angles';
import { type Components, toComponents } from './conventions';
import { EULER_ORDERS, type EulerFrame, type EulerReading, toEuler } from './euler';
import { type AxisAngle, toAxisAngle } from './polar';
import { neg, type Quat } from './quat';
import { type Matrix3, toMatrix3 } from './rotation';

/** Euler angles read from the rotation, with the same angles in degrees. */
export interface EulerForm extends EulerReading {
  readonly degrees: readonly [number, number, number];
}

export interface RotationForms {
  /** The quaternion as given, and −q, the same rotation. */
  readonly quaternion: Quat;
  readonly negated: Quat;
  /** Four numbers in each order, for q and for −q. */
  readonly components: {
    readonly wxyz: Components;
    readonly xyzw: Components;
    readonly negatedWxyz: Components;
    readonly negatedXyzw: Components;
  };
  /** Axis and angle of q itself (fromAxisAngle gives back q, not −q), angle also in degrees. */
  readonly axisAngle: AxisAngle & { readonly degrees: number };
  readonly matrix: Matrix3;
  /** All 24 conventions: for each order of EULER_ORDERS, intrinsic then extrinsic. */
  readonly euler: readonly EulerForm[];
}

const FRAMES: readonly EulerFrame[] = ['intrinsic', 'extrinsic'];

/**
 * Every form of the rotation q. Precondition: q is a unit quaternion (parseRotation's
 * `rotation` is). At gimbal lock an Euler form says so (`lockedAngle`) and is still finite.
 */
export function rotationForms(q: Quat): RotationForms {
  const negated = neg(q);
  const axisAngle = toAxisAngle(q);
  const euler = EULER_ORDERS.flatMap((order) =>
    FRAMES.map((frame): EulerForm => {
      const reading = toEuler(q, order, frame);
      const [a, b, c] = reading.angles;
      return { ...reading, degrees: [radToDeg(a), radToDeg(b), radToDeg(c)] };
    }),
  );
  return {
    quaternion: q,
    negated,
    components: {
      wxyz: toComponents(q, 'wxyz'),
      xyzw: toComponents(q, 'xyzw'),
      negatedWxyz: toComponents(negated, 'wxyz'),
      negatedXyzw: toComponents(negated, 'xyzw'),
    },
    axisAngle: { ...axisAngle, degrees: radToDeg(axisAngle.angle) },
    matrix: toMatrix3(q),
    euler,
  };
}
