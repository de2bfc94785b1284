import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  angleBetween,
  anyPerpendicular,
  cross,
  dot,
  greatArcInto,
  length,
  normalizeVec3,
  scale,
  type Vec3,
  vec3,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
  ZERO3,
} from '../../src/quaternion';
import { nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

/** The i-th xyz triplet of a buffer. */
function sampleAt(buffer: Float32Array | Float64Array, i: number): Vec3 {
  return vec3(
    buffer[3 * i] ?? Number.NaN,
    buffer[3 * i + 1] ?? Number.NaN,
    buffer[3 * i + 2] ?? Number.NaN,
  );
}

const sampleCount = fc.integer({ min: 2, max: 40 });
const radius = fc.double({ noNaN: true, min: 0.1, max: 10 });

describe('greatArcInto: the shorter great-circle arc from a to b', () => {
  it('runs a quarter circle from x to y on the unit sphere', () => {
    const out = new Float64Array(9);
    expect(greatArcInto(out, X_AXIS, vec3(0, 3, 0), 3)).toBe(3);
    expect(sampleAt(out, 0)).toBeVec3CloseTo(X_AXIS, 1e-15);
    expect(sampleAt(out, 1)).toBeVec3CloseTo(vec3(Math.SQRT1_2, Math.SQRT1_2, 0), 1e-15);
    expect(sampleAt(out, 2)).toBeVec3CloseTo(Y_AXIS, 1e-15);
  });

  it('starts at a, ends at b, stays on the sphere and in the plane of a and b, in even steps', () => {
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, sampleCount, radius, (a, b, count, r) => {
        const u = normalizeVec3(a);
        const v = normalizeVec3(b);
        const total = angleBetween(u, v);
        // Nearly opposite directions have no well-defined shorter arc; they get their own test.
        fc.pre(total < Math.PI - 1e-6);
        const out = new Float64Array(3 * count);
        expect(greatArcInto(out, a, b, count, r)).toBe(count);
        // Near-opposite directions define their plane only to about 1e−16 / sin(angle) ≤ 1e−10.
        const tolerance = 1e-9 * r;
        expect(sampleAt(out, 0)).toBeVec3CloseTo(scale(u, r), tolerance);
        expect(sampleAt(out, count - 1)).toBeVec3CloseTo(scale(v, r), tolerance);
        const normal = cross(u, v);
        for (let i = 0; i < count; i++) {
          const sample = sampleAt(out, i);
          expect(Math.abs(length(sample) - r)).toBeLessThanOrEqual(tolerance);
          expect(Math.abs(dot(sample, normal))).toBeLessThanOrEqual(tolerance);
          const expectedAngle = (total * i) / (count - 1);
          expect(Math.abs(angleBetween(sample, u) - expectedAngle)).toBeLessThanOrEqual(1e-9);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('gives a single point for equal directions', () => {
    const out = new Float64Array(12);
    expect(greatArcInto(out, vec3(0, 0, 2), vec3(0, 0, 5), 4, 3)).toBe(4);
    for (let i = 0; i < 4; i++) expect(sampleAt(out, i)).toBeVec3CloseTo(vec3(0, 0, 3), 1e-15);
  });

  it('gives the half circle through anyPerpendicular(a) for opposite directions', () => {
    for (const a of [X_AXIS, vec3(1, 2, 3), vec3(0, 0, -4)]) {
      const u = normalizeVec3(a);
      const out = new Float64Array(15);
      expect(greatArcInto(out, a, scale(a, -2), 5)).toBe(5);
      expect(sampleAt(out, 0)).toBeVec3CloseTo(u, 1e-15);
      expect(sampleAt(out, 2)).toBeVec3CloseTo(anyPerpendicular(u), 1e-15);
      expect(sampleAt(out, 4)).toBeVec3CloseTo(scale(u, -1), 1e-15);
    }
  });

  it('fills a Float32Array to single precision and writes only 3·count numbers', () => {
    const out = new Float32Array(12).fill(42);
    expect(greatArcInto(out, Z_AXIS, X_AXIS, 3)).toBe(3);
    expect(sampleAt(out, 1)).toBeVec3CloseTo(vec3(Math.SQRT1_2, 0, Math.SQRT1_2), 1e-7);
    expect(Array.from(out.subarray(9))).toEqual([42, 42, 42]);
  });

  it('returns 0 and writes nothing when a vector is zero or not finite', () => {
    const out = new Float64Array(6).fill(7);
    expect(greatArcInto(out, ZERO3, X_AXIS, 2)).toBe(0);
    expect(greatArcInto(out, X_AXIS, ZERO3, 2)).toBe(0);
    expect(greatArcInto(out, vec3(Number.NaN, 0, 0), X_AXIS, 2)).toBe(0);
    expect(greatArcInto(out, X_AXIS, vec3(0, Number.POSITIVE_INFINITY, 0), 2)).toBe(0);
    expect(Array.from(out)).toEqual([7, 7, 7, 7, 7, 7]);
  });

  it('throws a RangeError for count < 2, a fractional count or a too-small buffer', () => {
    expect(() => greatArcInto(new Float64Array(30), X_AXIS, Y_AXIS, 1)).toThrow(RangeError);
    expect(() => greatArcInto(new Float64Array(30), X_AXIS, Y_AXIS, 2.5)).toThrow(RangeError);
    expect(() => greatArcInto(new Float64Array(8), X_AXIS, Y_AXIS, 3)).toThrow(
      'An arc needs at least 2 samples and room for 3 numbers each (count 3, buffer 8).',
    );
  });
});
