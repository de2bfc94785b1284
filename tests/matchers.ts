/**
 * Tolerance matchers for quaternions and vectors, registered in tests/setup.ts.
 * Floating-point results are never compared exactly (STYLE.md, Tests). The tolerance is the
 * largest allowed difference of any one component.
 */
import type { MatcherState } from 'vitest';
import type { Quat, Vec3 } from '../src/quaternion';

/** The default largest component difference. */
export const DEFAULT_TOLERANCE = 1e-9;

interface QuaternionMatchers<R = unknown> {
  /** Same rotation: received ≈ expected or received ≈ −expected (q and −q rotate alike). */
  toBeQuatCloseTo(expected: Quat, tolerance?: number): R;
  /** Same quaternion, sign included: received ≈ expected component by component. */
  toEqualQuat(expected: Quat, tolerance?: number): R;
  /** Same vector: received ≈ expected component by component. */
  toBeVec3CloseTo(expected: Vec3, tolerance?: number): R;
}

declare module 'vitest' {
  // The type parameter must match vitest's own declaration for the interfaces to merge.
  // biome-ignore lint/suspicious/noExplicitAny: vitest declares Matchers<T = any>.
  interface Matchers<T = any> extends QuaternionMatchers<T> {}
}

interface MatcherOutcome {
  pass: boolean;
  message: () => string;
}

const QUAT_KEYS = ['w', 'x', 'y', 'z'] as const;
const VEC3_KEYS = ['x', 'y', 'z'] as const;

function hasNumbers<K extends string>(
  value: unknown,
  keys: readonly K[],
): value is Record<K, number> {
  if (typeof value !== 'object' || value === null) return false;
  const record = value as Record<string, unknown>;
  return keys.every((key) => typeof record[key] === 'number');
}

/** Largest |a_k − b_k|; NaN if any component is NaN, so that NaN never passes. */
function largestDifference<K extends string>(
  a: Record<K, number>,
  b: Record<K, number>,
  keys: readonly K[],
): number {
  let largest = 0;
  for (const key of keys) {
    const d = Math.abs(a[key] - b[key]);
    if (Number.isNaN(d)) return Number.NaN;
    largest = Math.max(largest, d);
  }
  return largest;
}

function format<K extends string>(value: Record<K, number>, keys: readonly K[]): string {
  return `(${keys.map((key) => `${key}: ${value[key]}`).join(', ')})`;
}

function negated(q: Quat): Quat {
  return { w: -q.w, x: -q.x, y: -q.y, z: -q.z };
}

function badTolerance(tolerance: number): MatcherOutcome | undefined {
  if (Number.isFinite(tolerance) && tolerance >= 0) return undefined;
  return {
    pass: false,
    message: () => `the tolerance must be a finite number ≥ 0, got ${tolerance}`,
  };
}

function notA(kind: string, keys: readonly string[], received: unknown): MatcherOutcome {
  return {
    pass: false,
    message: () =>
      `expected a ${kind} with numeric components ${keys.join(', ')}, received ${JSON.stringify(received)}`,
  };
}

function toEqualQuat(
  this: MatcherState,
  received: unknown,
  expected: Quat,
  tolerance = DEFAULT_TOLERANCE,
): MatcherOutcome {
  const invalid = badTolerance(tolerance);
  if (invalid) return invalid;
  if (!hasNumbers(received, QUAT_KEYS)) return notA('quaternion', QUAT_KEYS, received);
  const difference = largestDifference(received, expected, QUAT_KEYS);
  const not = this.isNot ? 'not ' : '';
  return {
    pass: difference <= tolerance,
    message: () =>
      `expected quaternion ${format(received, QUAT_KEYS)}\n` +
      `${not}to equal (sign included) ${format(expected, QUAT_KEYS)}\n` +
      `within ${tolerance}; the largest component difference is ${difference}`,
  };
}

function toBeQuatCloseTo(
  this: MatcherState,
  received: unknown,
  expected: Quat,
  tolerance = DEFAULT_TOLERANCE,
): MatcherOutcome {
  const invalid = badTolerance(tolerance);
  if (invalid) return invalid;
  if (!hasNumbers(received, QUAT_KEYS)) return notA('quaternion', QUAT_KEYS, received);
  const toPlus = largestDifference(received, expected, QUAT_KEYS);
  const toMinus = largestDifference(received, negated(expected), QUAT_KEYS);
  const not = this.isNot ? 'not ' : '';
  return {
    pass: toPlus <= tolerance || toMinus <= tolerance,
    message: () =>
      `expected quaternion ${format(received, QUAT_KEYS)}\n` +
      `${not}to be the same rotation as ±${format(expected, QUAT_KEYS)}\n` +
      `within ${tolerance}; the largest component difference is ${toPlus} from +expected ` +
      `and ${toMinus} from −expected`,
  };
}

function toBeVec3CloseTo(
  this: MatcherState,
  received: unknown,
  expected: Vec3,
  tolerance = DEFAULT_TOLERANCE,
): MatcherOutcome {
  const invalid = badTolerance(tolerance);
  if (invalid) return invalid;
  if (!hasNumbers(received, VEC3_KEYS)) return notA('vector', VEC3_KEYS, received);
  const difference = largestDifference(received, expected, VEC3_KEYS);
  const not = this.isNot ? 'not ' : '';
  return {
    pass: difference <= tolerance,
    message: () =>
      `expected vector ${format(received, VEC3_KEYS)}\n` +
      `${not}to be close to ${format(expected, VEC3_KEYS)}\n` +
      `within ${tolerance}; the largest component difference is ${difference}`,
  };
}

/** The matchers, for `expect.extend`. */
export const quaternionMatchers = { toBeQuatCloseTo, toEqualQuat, toBeVec3CloseTo };
