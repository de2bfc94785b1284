import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  cross,
  dot,
  type FramingLens,
  type FramingSpec,
  frameView,
  framingDirection,
  framingDistance,
  length,
  MAX_ELEVATION,
  MIN_ELEVATION,
  scale,
  type Vec3,
  vec3,
} from '../../src/quaternion';
import { nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';
import { meetsThresholds, reportView } from '../framingCheck';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

const LENS: FramingLens = {
  tanHalfHeight: Math.tan((19 * Math.PI) / 180),
  tanHalfWidth: Math.tan((22 * Math.PI) / 180),
  minDistance: 1.5,
  maxDistance: 12,
  margin: 1.15,
};
const LOOK = vec3(3.1, -3.9, 2.4);

/** An ellipse about the origin, cos t·a + sin t·b, as the product's trace is. */
function ellipse(a: Vec3, b: Vec3, count = 32): Vec3[] {
  return Array.from({ length: count }, (_, i) => {
    const t = (2 * Math.PI * i) / count;
    return vec3(
      Math.cos(t) * a.x + Math.sin(t) * b.x,
      Math.cos(t) * a.y + Math.sin(t) * b.y,
      Math.cos(t) * a.z + Math.sin(t) * b.z,
    );
  });
}

function spec(arrows: Vec3[], traces: Vec3[][] = []): FramingSpec {
  return { poses: [{ arrows, traces }], extent: [], preferred: LOOK };
}

/** Directions spread over the sphere at the elevations the framing may use. */
const PROBES: readonly Vec3[] = (() => {
  const out: Vec3[] = [];
  const count = 1400;
  for (let i = 0; i < count; i++) {
    const z = 1 - (2 * (i + 0.5)) / count;
    const e = Math.asin(z);
    if (e < MIN_ELEVATION || e > MAX_ELEVATION) continue;
    const a = i * Math.PI * (3 - Math.sqrt(5));
    out.push(vec3(Math.cos(e) * Math.cos(a), Math.cos(e) * Math.sin(a), z));
  }
  return out;
})();

/** True when some direction meets every threshold by a margin: the picture allows a view. */
function allowsAView(s: FramingSpec): boolean {
  return PROBES.some((c) => {
    const r = reportView(s, c);
    return r.arrowFraction >= 0.45 && r.pairShare >= 1.25 && r.traceFacing >= 0.45;
  });
}

describe('framingDirection', () => {
  it('meets every threshold whenever the picture allows it: three arrows and a trace', () => {
    fc.assert(
      fc.property(
        nonZeroVec3,
        nonZeroVec3,
        nonZeroVec3,
        nonZeroVec3,
        nonZeroVec3,
        (a, b, c, u, v) => {
          // A trace flattened into a segment has no side to be seen from: only a trace that is
          // visibly a curve (its axes at least 1:100) must face the camera.
          fc.pre(length(cross(u, v)) >= 0.01 * Math.max(length(u), length(v)) ** 2);
          const s = spec([a, b, c], [ellipse(u, v)]);
          fc.pre(allowsAView(s));
          const r = reportView(s, framingDirection(s));
          expect(meetsThresholds(r, 0.999), JSON.stringify(r)).toBe(true);
        },
      ),
      PROPERTY_RUNS,
    );
  });

  it('keeps the default look when the picture leaves the choice free', () => {
    const c = framingDirection(spec([]));
    expect(length(cross(c, scale(LOOK, 1 / length(LOOK))))).toBeLessThan(1e-9);
  });

  it('gives the same camera for the same picture', () => {
    const s = spec([vec3(0, 0, 1), vec3(0.3, 0.9, 0.2), vec3(-0.5, 0.6, 0.6)]);
    expect(framingDirection(s)).toEqual(framingDirection(s));
  });

  it('turns away from an arrow that points at the default look', () => {
    const along = vec3(3.1, -3.9, 2.4);
    const r = reportView(
      spec([along, vec3(0, 0, 1)]),
      framingDirection(spec([along, vec3(0, 0, 1)])),
    );
    expect(r.arrowFraction).toBeGreaterThan(0.35);
    expect(reportView(spec([along]), LOOK).arrowFraction).toBeLessThan(1e-9);
  });

  it('skips what has no direction: zero arrows, parallel pairs, a trace shrunk to a point', () => {
    const base = [vec3(0, 0, 1), vec3(1, 0.2, 0.3)];
    const plain = framingDirection(spec(base));
    const zero = vec3(0, 0, 0);
    expect(framingDirection(spec([...base, zero], [ellipse(zero, zero)]))).toEqual(plain);
    const parallel = framingDirection(spec([...base, vec3(0, 0, 2), vec3(0, 0, -1)]));
    expect(meetsThresholds(reportView(spec(base), parallel))).toBe(true);
  });

  it('sees a circle about z broadside and its axis not end-on', () => {
    const s = spec([vec3(0, 0, 1)], [ellipse(vec3(1, 0, 0), vec3(0, 1, 0))]);
    const r = reportView(s, framingDirection(s));
    expect(r.traceFacing).toBeGreaterThan(0.35);
    expect(r.arrowFraction).toBeGreaterThan(0.35);
  });
});

describe('framingDistance', () => {
  it('fits every point in the lens, within the distance bounds', () => {
    fc.assert(
      fc.property(
        fc.array(nonZeroVec3, { minLength: 1, maxLength: 6 }),
        fc.constantFrom(...PROBES),
        (points, c) => {
          const small = points.map((p) => scale(p, 1.6 / Math.max(length(p), 1)));
          const distance = framingDistance(c, small, LENS);
          expect(distance).toBeGreaterThanOrEqual(LENS.minDistance);
          expect(distance).toBeLessThanOrEqual(LENS.maxDistance);
          const side = scale(cross(vec3(0, 0, 1), c), 1 / length(cross(vec3(0, 0, 1), c)));
          const up = cross(c, side);
          for (const p of small) {
            const ahead = distance - dot(p, c);
            expect(ahead).toBeGreaterThan(0);
            expect(Math.abs(dot(p, up)) / ahead).toBeLessThanOrEqual(LENS.tanHalfHeight + 1e-9);
            expect(Math.abs(dot(p, side)) / ahead).toBeLessThanOrEqual(LENS.tanHalfWidth + 1e-9);
          }
        },
      ),
      PROPERTY_RUNS,
    );
  });
});

describe('frameView', () => {
  it('places the camera at direction × distance and ignores points that are not finite', () => {
    const view = frameView(
      { ...spec([vec3(0, 0, 1), vec3(Number.NaN, 0, 0)]), extent: [vec3(Infinity, 0, 0)] },
      LENS,
    );
    expect(Number.isFinite(view.distance)).toBe(true);
    expect(view.position.x).toBeCloseTo(view.direction.x * view.distance, 12);
    expect(length(view.direction)).toBeCloseTo(1, 12);
  });
});
