import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import { slerpModel, slerpNow } from '../../src/chapters/slerp/model';
import { type SlerpSlice, slerpState } from '../../src/chapters/slerp/state';
import {
  circumcircle,
  dot,
  inverseStereographic,
  length,
  neg,
  type Quat,
  stereographic,
  sub,
  type Vec3,
  vec3,
} from '../../src/quaternion';
import { CLIP_RADIUS } from '../../src/scene/stereographicView';
import { PROPERTY_TIMEOUT_MS, unitVec3 } from '../arbitraries';

// Each run builds the chapter's whole model (four ways, sampled): slow on a busy machine.
vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

/** |a − b| in ℝ⁴. */
function quatDistance(a: Quat, b: Quat): number {
  return Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
}

function points(run: Float32Array): Vec3[] {
  return Array.from({ length: run.length / 3 }, (_, i) =>
    vec3(run[3 * i] ?? 0, run[3 * i + 1] ?? 0, run[3 * i + 2] ?? 0),
  );
}

/**
 * Quaternion angles of the ends, uniform over (−3.1, 3.1) rad. fc.double draws uniformly over
 * the floats' bit patterns, so almost all of its values would be tiny and the ends equal.
 */
const endAngle = fc.noBias(fc.integer({ min: -31_000, max: 31_000 })).map((k) => k / 10_000);
const slices = fc
  .record({ n0: unitVec3, phi0: endAngle, n1: unitVec3, phi1: endAngle })
  .map((ends): SlerpSlice => ({ ...slerpState.defaults, ...ends }));

/** Float32 samples: a relative 1e−5 is far below a pixel and far above their rounding. */
const near = (a: number, b: number, scale: number) => Math.abs(a - b) <= 1e-5 * Math.max(1, scale);

describe('the slerp chapter on the 3-sphere', () => {
  it(
    'draws slerp both ways on one circle, the projection of one great circle, from q₀ to ±q₁',
    () => {
      fc.assert(
        fc.property(slices, (slice) => {
          const model = slerpModel(slice);
          const { way, sphere } = model;
          fc.pre(way.kind === 'general');
          const drawn = [...sphere.runs.short, ...sphere.runs.long].flatMap(points);
          // The circle through σ(q₀) and σ(±q₁); a great circle through −1 would be a line.
          const [a, b, c] = [way.q0, way.shortEnd, way.longEnd].map(stereographic);
          fc.pre(a !== null && b !== null && c !== null);
          const circle = circumcircle(a as Vec3, b as Vec3, c as Vec3);
          fc.pre(circle.radius < 50);
          for (const v of drawn) {
            expect(length(v)).toBeLessThanOrEqual(CLIP_RADIUS + 1e-5);
            const off = sub(v, circle.center);
            expect(near(length(off), circle.radius, circle.radius)).toBe(true);
            expect(near(dot(off, circle.normal), 0, circle.radius)).toBe(true);
          }
          // Each way starts at q₀ where it is drawn from there, and ends at its own end.
          const first = sphere.runs.short[0];
          if (first && length(a as Vec3) < CLIP_RADIUS * 0.9) {
            expect(length(sub(points(first)[0] as Vec3, a as Vec3))).toBeLessThan(1e-5);
          }
          const now = slerpNow(model, 1);
          const endShort = now.sphereAt.short;
          const endLong = now.sphereAt.long;
          if (endShort)
            expect(length(sub(endShort, b as Vec3))).toBeLessThan(
              1e-9 * (1 + length(b as Vec3)) + 1e-9,
            );
          if (endLong)
            expect(length(sub(endLong, c as Vec3))).toBeLessThan(
              1e-9 * (1 + length(c as Vec3)) + 1e-9,
            );
        }),
        { numRuns: 300 },
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('starts the Euler blend at q₀ itself, not −q₀, and ends it at q₁ or −q₁', () => {
    // Compared on S³ (σ⁻¹ of the drawn point), where σ's blow-up near −1 does not count. The
    // end is as near ±q₁ as Euler XYZ reads q₁: with asin, as three.js does, which keeps only
    // about half the digits next to gimbal lock.
    const gap = (v: Vec3 | null, q: Quat) =>
      v === null ? Number.POSITIVE_INFINITY : quatDistance(inverseStereographic(v), q);
    fc.assert(
      fc.property(slices, (slice) => {
        const model = slerpModel(slice);
        const { way } = model;
        // A point at −1 is not drawn (σ has no value there): ends away from it.
        fc.pre(way.q0.w > -1 + 1e-6 && Math.abs(way.q1.w) < 1 - 1e-6);
        expect(gap(slerpNow(model, 0).sphereAt.euler, way.q0)).toBeLessThan(1e-12);
        const end = slerpNow(model, 1).sphereAt.euler;
        expect(Math.min(gap(end, way.q1), gap(end, neg(way.q1)))).toBeLessThan(1e-6);
      }),
      { numRuns: 300 },
    );
  });

  it('marks q₁ and −q₁ as two points, and never yields NaN', () => {
    fc.assert(
      fc.property(slices, fc.double({ min: 0, max: 1, noNaN: true }), (slice, t) => {
        const model = slerpModel(slice);
        const now = slerpNow(model, t);
        const shown = [
          model.sphere.q0,
          model.sphere.q1,
          model.sphere.minusQ1,
          ...Object.values(now.sphereAt),
        ];
        for (const v of shown) if (v) expect(Number.isFinite(v.x + v.y + v.z)).toBe(true);
        for (const runs of Object.values(model.sphere.runs))
          for (const run of runs) for (const x of run) expect(Number.isFinite(x)).toBe(true);
        const { q1, minusQ1 } = model.sphere;
        if (q1 && minusQ1) {
          // σ(−q) = −vec q/(1 − w): the same line through the origin, the other side.
          expect(dot(q1, minusQ1)).toBeLessThanOrEqual(1e-12);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('draws no line for slerp the short way when q₁ = ±q₀, and keeps the long way', () => {
    const same = slerpModel({
      ...slerpState.defaults,
      n1: slerpState.defaults.n0,
      phi1: slerpState.defaults.phi0,
    });
    expect(same.way.kind).toBe('same');
    expect(same.sphere.runs.short).toEqual([]);
    expect(same.sphere.runs.long.length).toBeGreaterThan(0);
  });
});
