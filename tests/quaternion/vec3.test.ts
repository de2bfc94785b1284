import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  add,
  angleBetween,
  anyPerpendicular,
  cross,
  distanceToAxis,
  dot,
  length,
  normalizeVec3,
  perpendicularPart,
  scale,
  sub,
  vec3,
  vec3CloseTo,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
  ZERO3,
} from '../../src/quaternion';
import { nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitVec3 } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

describe('constants and arithmetic', () => {
  it('the axis constants are the frozen unit vectors, and ZERO3 is frozen too', () => {
    expect(X_AXIS).toEqual({ x: 1, y: 0, z: 0 });
    expect(Y_AXIS).toEqual({ x: 0, y: 1, z: 0 });
    expect(Z_AXIS).toEqual({ x: 0, y: 0, z: 1 });
    expect(ZERO3).toEqual({ x: 0, y: 0, z: 0 });
    for (const v of [X_AXIS, Y_AXIS, Z_AXIS, ZERO3]) expect(Object.isFrozen(v)).toBe(true);
  });

  it('vec3, add, sub and scale work component by component', () => {
    expect(vec3(1, 2, 3)).toEqual({ x: 1, y: 2, z: 3 });
    expect(add(vec3(1, 2, 3), vec3(10, 20, 30))).toEqual({ x: 11, y: 22, z: 33 });
    expect(sub(vec3(1, 2, 3), vec3(10, 20, 30))).toEqual({ x: -9, y: -18, z: -27 });
    expect(scale(vec3(1, -2, 3), -2)).toEqual({ x: -2, y: 4, z: -6 });
  });

  it('dot of (1, 2, 3) and (4, −5, 6) is 12', () => {
    expect(dot(vec3(1, 2, 3), vec3(4, -5, 6))).toBe(12);
  });

  it('cross is right-handed: x × y = z, y × z = x, z × x = y, y × x = −z', () => {
    expect(cross(X_AXIS, Y_AXIS)).toBeVec3CloseTo(Z_AXIS, 0);
    expect(cross(Y_AXIS, Z_AXIS)).toBeVec3CloseTo(X_AXIS, 0);
    expect(cross(Z_AXIS, X_AXIS)).toBeVec3CloseTo(Y_AXIS, 0);
    expect(cross(Y_AXIS, X_AXIS)).toBeVec3CloseTo(vec3(0, 0, -1), 0);
  });

  it('cross is perpendicular to both factors', () => {
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, (a, b) => {
        const c = cross(a, b);
        const tolerance = 1e-14 * length(a) * length(b) * (length(a) + length(b));
        expect(Math.abs(dot(c, a))).toBeLessThanOrEqual(tolerance);
        expect(Math.abs(dot(c, b))).toBeLessThanOrEqual(tolerance);
      }),
      PROPERTY_RUNS,
    );
  });

  it('length of (2, 3, 6) is 7, and it does not overflow', () => {
    expect(length(vec3(2, 3, 6))).toBe(7);
    expect(length(vec3(3e200, 4e200, 0)) / 5e200).toBeCloseTo(1, 14);
  });
});

describe('normalizeVec3', () => {
  it('gives a unit vector in the same direction', () => {
    fc.assert(
      fc.property(nonZeroVec3, (v) => {
        const n = normalizeVec3(v);
        expect(Math.abs(length(n) - 1)).toBeLessThanOrEqual(1e-15);
        expect(scale(n, length(v))).toBeVec3CloseTo(v, 1e-14 * length(v));
      }),
      PROPERTY_RUNS,
    );
  });

  it('throws a RangeError naming the vector when it is zero', () => {
    expect(() => normalizeVec3(ZERO3)).toThrow(RangeError);
    expect(() => normalizeVec3(ZERO3)).toThrow('The vector has no direction: its length is 0');
    expect(() => normalizeVec3(ZERO3, 'axis of q')).toThrow('The axis of q has no direction');
  });

  it('throws a RangeError for a non-finite vector', () => {
    expect(() => normalizeVec3(vec3(Number.NaN, 0, 0))).toThrow(RangeError);
    expect(() => normalizeVec3(vec3(0, Number.NEGATIVE_INFINITY, 0))).toThrow(RangeError);
  });
});

describe('perpendicularPart and distanceToAxis', () => {
  it('split (1, 2, 3) about z into (1, 2, 0) at distance √5', () => {
    expect(perpendicularPart(vec3(1, 2, 3), Z_AXIS)).toBeVec3CloseTo(vec3(1, 2, 0), 0);
    expect(distanceToAxis(vec3(1, 2, 3), Z_AXIS)).toBeCloseTo(Math.sqrt(5), 15);
  });

  it('the perpendicular part is perpendicular, and what is left is along the axis', () => {
    fc.assert(
      fc.property(nonZeroVec3, unitVec3, (v, n) => {
        const perpendicular = perpendicularPart(v, n);
        const along = sub(v, perpendicular);
        const tolerance = 1e-13 * length(v);
        expect(Math.abs(dot(perpendicular, n))).toBeLessThanOrEqual(tolerance);
        expect(length(cross(along, n))).toBeLessThanOrEqual(tolerance);
        expect(Math.abs(distanceToAxis(v, n) - length(perpendicular))).toBeLessThanOrEqual(
          tolerance,
        );
      }),
      PROPERTY_RUNS,
    );
  });

  it('the distance of a point on the axis is 0, even far out', () => {
    expect(distanceToAxis(vec3(0, 0, -1e6), Z_AXIS)).toBe(0);
  });
});

describe('angleBetween', () => {
  it('knows 0, π/2 and π', () => {
    expect(angleBetween(X_AXIS, vec3(2, 0, 0))).toBe(0);
    expect(angleBetween(X_AXIS, Y_AXIS)).toBeCloseTo(Math.PI / 2, 15);
    expect(angleBetween(X_AXIS, vec3(-3, 0, 0))).toBeCloseTo(Math.PI, 15);
    expect(angleBetween(vec3(1, 1, 0), vec3(0, 5, 0))).toBeCloseTo(Math.PI / 4, 15);
  });

  it('stays accurate for tiny angles, where acos would return 0', () => {
    const tiny = 1e-9;
    const turned = vec3(Math.cos(tiny), Math.sin(tiny), 0);
    expect(angleBetween(X_AXIS, turned) / tiny).toBeCloseTo(1, 6);
    expect((Math.PI - angleBetween(vec3(-1, 0, 0), turned)) / tiny).toBeCloseTo(1, 6);
  });

  it('is symmetric and lies in [0, π]', () => {
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, (a, b) => {
        const angle = angleBetween(a, b);
        expect(angle).toBeGreaterThanOrEqual(0);
        expect(angle).toBeLessThanOrEqual(Math.PI);
        expect(angleBetween(b, a)).toBe(angle);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('anyPerpendicular', () => {
  it('gives a unit vector perpendicular to any unit vector', () => {
    fc.assert(
      fc.property(unitVec3, (n) => {
        const u = anyPerpendicular(n);
        expect(Math.abs(length(u) - 1)).toBeLessThanOrEqual(1e-15);
        expect(Math.abs(dot(u, n))).toBeLessThanOrEqual(1e-15);
      }),
      PROPERTY_RUNS,
    );
  });

  it('works for the coordinate axes themselves', () => {
    for (const n of [X_AXIS, Y_AXIS, Z_AXIS, vec3(0, 0, -1)]) {
      expect(Math.abs(dot(anyPerpendicular(n), n))).toBe(0);
      expect(length(anyPerpendicular(n))).toBe(1);
    }
  });
});

describe('vec3CloseTo', () => {
  it('compares every component within the tolerance (default 1e−9)', () => {
    expect(vec3CloseTo(vec3(1, 2, 3), vec3(1, 2, 3 + 1e-10))).toBe(true);
    expect(vec3CloseTo(vec3(1, 2, 3), vec3(1, 2 + 1e-8, 3))).toBe(false);
    expect(vec3CloseTo(vec3(1, 2, 3), vec3(1.1, 2, 3), 0.2)).toBe(true);
    expect(vec3CloseTo(vec3(Number.NaN, 0, 0), vec3(Number.NaN, 0, 0))).toBe(false);
  });
});
