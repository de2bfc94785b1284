import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  checkMatrix3,
  determinant3,
  fromAxisAngle,
  fromMatrix3,
  isRotationMatrix,
  type Matrix3,
  quat,
  toMatrix3,
  vec3,
} from '../../src/quaternion';
import { PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

const spread = fc.integer({ min: -1_000_000, max: 1_000_000 }).map((n) => n / 1_000_000);
const spreadUnitQuat = fc
  .tuple(spread, spread, spread, spread)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) >= 1e-3)
  .map(([w, x, y, z]) => {
    const n = Math.hypot(w, x, y, z);
    return quat(w / n, x / n, y / n, z / n);
  });

describe('reading the quaternion back from its rotation matrix', () => {
  it(
    'fromMatrix3(toMatrix3(q)) is q or −q, and the matrix passes the checks',
    () => {
      fc.assert(
        fc.property(spreadUnitQuat, (q) => {
          const m = toMatrix3(q);
          expect(fromMatrix3(m)).toBeQuatCloseTo(q, 1e-12);
          expect(checkMatrix3(m).orthonormalityError).toBeLessThan(1e-14);
          expect(determinant3(m)).toBeCloseTo(1, 14);
          expect(isRotationMatrix(m)).toBe(true);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('reads the half turns, where w = 0 and the diagonal decides (every branch)', () => {
    for (const axis of [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(0, 0.6, 0.8)]) {
      const half = fromAxisAngle(axis, Math.PI);
      expect(fromMatrix3(toMatrix3(half))).toBeQuatCloseTo(half, 1e-15);
    }
  });

  it('tells a mirror from a rotation by the sign of the determinant', () => {
    const mirror: Matrix3 = [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, -1],
    ];
    expect(checkMatrix3(mirror)).toEqual({ orthonormalityError: 0, determinant: -1 });
    expect(isRotationMatrix(mirror)).toBe(false);
  });
});
