/**
 * What parseRotation returns: the form a text was read as, with the values it had, or the
 * reason it was refused, with the values a message needs. Plain data, for the UI to word.
 */
import type { ComponentOrder, Components } from './conventions';
import type { EulerAngles, EulerOrder } from './euler';
import type { Quat } from './quat';
import type { Matrix3 } from './rotation';
import type { QuaternionLibrary } from './rotationText';
import type { Vec3 } from './vec3';

export type AngleUnit = 'deg' | 'rad';

/** Why a quaternion's numbers were read in the order they were. */
export type OrderBasis =
  /** A constructor call fixes the order: this library's. */
  | { readonly code: 'library'; readonly library: QuaternionLibrary }
  /** The components were labelled w, x, y, z. */
  | { readonly code: 'labelled' }
  /**
   * Bare numbers with ±1 at one end and zeros elsewhere: read with the ±1 as w they are the
   * identity, read the other way a half turn about an axis. The identity is what a program
   * prints before anything has turned, so that reading is the guess.
   */
  | { readonly code: 'identity' }
  /**
   * Bare numbers: both readings are unit quaternions of equal standing (the numbers cannot
   * tell which is w), so the house order, w-first, is used and the caller offers a toggle.
   */
  | { readonly code: 'ambiguous' };

/** What the text was read as. Every `rotation` is a unit quaternion. */
export type RotationInput =
  | {
      readonly kind: 'quaternion';
      /** The four numbers as written. */
      readonly values: Components;
      /** Their norm before normalising (1 for a unit quaternion). */
      readonly norm: number;
      /** The unit quaternion of each reading. */
      readonly readings: { readonly wxyz: Quat; readonly xyzw: Quat };
      /** The order used for `rotation`. */
      readonly order: ComponentOrder;
      readonly basis: OrderBasis;
    }
  | {
      readonly kind: 'axisAngle';
      readonly axis: Vec3;
      readonly angle: number;
      readonly unit: AngleUnit;
    }
  | {
      readonly kind: 'rotationVector';
      readonly vector: Vec3;
      readonly angle: number;
      readonly unit: AngleUnit;
    }
  | {
      readonly kind: 'matrix';
      readonly matrix: Matrix3;
      readonly orthonormalityError: number;
      readonly determinant: number;
    }
  | { readonly kind: 'euler'; readonly euler: EulerAngles; readonly unit: AngleUnit };

export type InputKind = RotationInput['kind'];

/** Why a text was not read as a rotation, with the values a message needs. */
export type RefusalReason =
  | { readonly code: 'empty' }
  /** A word or character that is neither a number nor a known keyword. */
  | { readonly code: 'notNumbers'; readonly fragment: string }
  /** A number that is NaN or ±∞ as written, or `norm` for a quaternion whose norm overflows. */
  | { readonly code: 'nonFinite'; readonly fragment: string }
  /** `kind` is null when the text named no form and the count fits none. */
  | {
      readonly code: 'wrongCount';
      readonly kind: InputKind | null;
      readonly count: number;
      readonly expected: readonly number[];
    }
  /** Three numbers and no word saying Euler (with an order) or rotation vector. */
  | { readonly code: 'bareTriple' }
  /** `1,5 2,5`: commas between digits and spaces between numbers (decimal commas?). */
  | { readonly code: 'ambiguousComma' }
  | { readonly code: 'mixedUnits' }
  | { readonly code: 'zeroQuaternion' }
  | { readonly code: 'zeroAxis' }
  /** `given` is null when `euler` was written without an order. */
  | {
      readonly code: 'unknownOrder';
      readonly given: string | null;
      readonly known: readonly EulerOrder[];
    }
  | { readonly code: 'notOrthonormal'; readonly error: number; readonly tolerance: number }
  /** Orthonormal, but det < 0: a mirror image, which no rotation makes. */
  | { readonly code: 'reflection'; readonly determinant: number };

export type ParsedRotation =
  | { readonly ok: true; readonly rotation: Quat; readonly input: RotationInput }
  | { readonly ok: false; readonly reason: RefusalReason };

export interface ParseOptions {
  /** The unit of angles when the text names none (not for rotation vectors: radians). */
  readonly angleUnit?: AngleUnit;
}

/** Every form a text can be read as, for a UI that names them. */
export const INPUT_KINDS: readonly InputKind[] = Object.freeze([
  'quaternion',
  'axisAngle',
  'rotationVector',
  'matrix',
  'euler',
] as const);

/** Every refusal code (the record makes tsc check that none is missing), for message tables. */
export const REFUSAL_CODES = Object.freeze(
  Object.keys({
    empty: true,
    notNumbers: true,
    nonFinite: true,
    wrongCount: true,
    bareTriple: true,
    ambiguousComma: true,
    mixedUnits: true,
    zeroQuaternion: true,
    zeroAxis: true,
    unknownOrder: true,
    notOrthonormal: true,
    reflection: true,
  } satisfies Record<RefusalReason['code'], true>) as RefusalReason['code'][],
);
