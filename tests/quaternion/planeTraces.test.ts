import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  fromPolar,
  fromVector,
  IDENTITY,
  leftActionPlaneTraceInto,
  mul,
  normalizeVec3,
  PLANE_SAMPLE_STRIDE,
  planeTurn,
  type Quat,
  quat,
  rightActionPlaneTraceInto,
  specialFrame,
  turnQuat,
  vec3,
  wrapAngle,
  Z_AXIS,
} from '../../src/quaternion';
import { angle, anyQuat, PROPERTY_RUNS, unitQuat, unitVec3 } from '../arbitraries';

const sampleCount = fc.integer({ min: 2, max: 30 });

/** The i-th sample of a plane trace, as the quaternion it came from. */
function sampleAt(out: Float64Array, i: number): Quat {
  const k = PLANE_SAMPLE_STRIDE * i;
  return quat(
    out[k] ?? Number.NaN,
    out[k + 2] ?? Number.NaN,
    out[k + 3] ?? Number.NaN,
    out[k + 1] ?? Number.NaN,
  );
}

/** A quaternion angle whose sine and cosine are both clear of zero. */
const generic = fc.double({ noNaN: true, min: 0.05, max: Math.PI / 2 - 0.05 });

describe('planeTurn: how far each 2+2 plane turned', () => {
  it('turns both planes by φ in q’s special frame (6.18), for any p', () => {
    fc.assert(
      fc.property(unitVec3, unitVec3, angle, generic, (n, m, phi, theta) => {
        const frame = specialFrame(fromVector(n), fromVector(m)).rotation;
        const q = fromPolar(n, phi);
        const p = fromPolar(m, theta);
        const p1 = turnQuat(frame, p);
        const qp1 = turnQuat(frame, mul(q, p));
        const turn = planeTurn(p1, qp1, 1e-6);
        if (turn.wz !== null) expect(wrapAngle(turn.wz - phi)).toBeCloseTo(0, 9);
        if (turn.xy !== null) expect(wrapAngle(turn.xy - phi)).toBeCloseTo(0, 9);
      }),
      PROPERTY_RUNS,
    );
  });

  it('has both angles whenever p is off q’s axis and not ±1', () => {
    const frame = specialFrame(fromVector(Z_AXIS), fromVector(vec3(1, 0, 1))).rotation;
    const q = fromPolar(Z_AXIS, 0.7);
    const p = fromPolar(vec3(Math.SQRT1_2, 0, Math.SQRT1_2), 0.4);
    const turn = planeTurn(turnQuat(frame, p), turnQuat(frame, mul(q, p)));
    expect(turn.wz).toBeCloseTo(0.7, 12);
    expect(turn.xy).toBeCloseTo(0.7, 12);
  });

  it('reads the xy part as x + k y, to the left of i', () => {
    // p = j: xy = k (angle 90°); k·j = −i: xy = −1 (angle 180°), a turn of +90°.
    expect(planeTurn(quat(0, 0, 1, 0), mul(quat(0, 0, 0, 1), quat(0, 0, 1, 0))).xy).toBeCloseTo(
      Math.PI / 2,
      14,
    );
  });

  it('has no angle for a plane part that is zero', () => {
    const turn = planeTurn(quat(1, 0, 0, 0), quat(0, 0, 0, 1));
    expect(turn.wz).toBeCloseTo(Math.PI / 2, 14);
    expect(turn.xy).toBeNull();
  });

  it('wraps the difference into (−π, π]', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const turn = planeTurn(a, b);
        for (const t of [turn.wz, turn.xy]) {
          if (t === null) continue;
          expect(t).toBeGreaterThan(-Math.PI);
          expect(t).toBeLessThanOrEqual(Math.PI);
        }
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('rightActionPlaneTraceInto: the planes of pq as φ runs', () => {
  it('agrees sample by sample with R (p fromPolar(n, φ)) R⁻¹', () => {
    fc.assert(
      fc.property(
        unitVec3,
        anyQuat,
        unitQuat,
        angle,
        angle,
        sampleCount,
        (n, p, frame, from, to, count) => {
          const out = new Float64Array(PLANE_SAMPLE_STRIDE * count);
          expect(rightActionPlaneTraceInto(out, n, p, frame, from, to, count)).toBe(out);
          for (let i = 0; i < count; i++) {
            const phi = from + ((to - from) * i) / (count - 1);
            const expected = turnQuat(frame, mul(p, fromPolar(n, phi)));
            expect(sampleAt(out, i)).toEqualQuat(expected, 1e-12);
          }
        },
      ),
      PROPERTY_RUNS,
    );
  });

  it('turns the (w, z) plane by φ and the (x, y) plane by −φ in q’s special frame', () => {
    const n = normalizeVec3(vec3(0.2, -0.5, 0.8));
    const m = vec3(1, 0.3, 0.1);
    const frame = specialFrame(fromVector(n), fromVector(m)).rotation;
    const p = fromPolar(m, 1.1);
    const phi = 0.7;
    const out = rightActionPlaneTraceInto(new Float64Array(8), n, p, frame, 0, phi, 2);
    const turn = planeTurn(sampleAt(out, 0), sampleAt(out, 1));
    expect(turn.wz).toBeCloseTo(phi, 12);
    expect(turn.xy).toBeCloseTo(-phi, 12);
  });
});

describe('leftActionPlaneTraceInto: the planes of qp as φ runs', () => {
  it('agrees sample by sample with R (fromPolar(n, φ) p) R⁻¹', () => {
    fc.assert(
      fc.property(
        unitVec3,
        anyQuat,
        unitQuat,
        angle,
        angle,
        sampleCount,
        (n, p, frame, from, to, count) => {
          const out = new Float64Array(PLANE_SAMPLE_STRIDE * count);
          expect(leftActionPlaneTraceInto(out, n, p, frame, from, to, count)).toBe(out);
          for (let i = 0; i < count; i++) {
            const phi = from + ((to - from) * i) / (count - 1);
            const expected = turnQuat(frame, mul(fromPolar(n, phi), p));
            expect(sampleAt(out, i)).toEqualQuat(expected, 1e-12);
          }
        },
      ),
      PROPERTY_RUNS,
    );
  });

  it('draws two circles about the origin in q’s special frame', () => {
    const n = normalizeVec3(vec3(0.2, -0.5, 0.8));
    const m = vec3(1, 0.3, 0.1);
    const frame = specialFrame(fromVector(n), fromVector(m)).rotation;
    const p = fromPolar(m, 1.1);
    const out = leftActionPlaneTraceInto(
      new Float64Array(4 * 9),
      n,
      p,
      frame,
      -Math.PI,
      Math.PI,
      9,
    );
    const p1 = turnQuat(frame, p);
    for (let i = 0; i < 9; i++) {
      const s = sampleAt(out, i);
      expect(Math.hypot(s.w, s.z)).toBeCloseTo(Math.hypot(p1.w, p1.z), 12);
      expect(Math.hypot(s.x, s.y)).toBeCloseTo(Math.hypot(p1.x, p1.y), 12);
    }
  });

  it('reads its inputs before writing, so a sample equals the product in the world frame', () => {
    const out = new Float64Array(8).fill(42);
    leftActionPlaneTraceInto(out, Z_AXIS, quat(1, 0, 0, 0), IDENTITY, 0, Math.PI / 2, 2);
    expect(sampleAt(out, 0)).toEqualQuat(quat(1, 0, 0, 0), 1e-15);
    expect(sampleAt(out, 1)).toEqualQuat(quat(0, 0, 0, 1), 1e-15);
  });

  it('writes only the first 4·count numbers of a larger buffer', () => {
    const out = new Float64Array(12).fill(42);
    leftActionPlaneTraceInto(out, Z_AXIS, quat(0, 1, 0, 0), IDENTITY, 0, 1, 2);
    expect(Array.from(out.subarray(8))).toEqual([42, 42, 42, 42]);
  });

  it('refuses a buffer too small or fewer than two samples', () => {
    const p = quat(1, 0, 0, 0);
    expect(() =>
      leftActionPlaneTraceInto(new Float64Array(7), Z_AXIS, p, IDENTITY, 0, 1, 2),
    ).toThrow(RangeError);
    expect(() =>
      leftActionPlaneTraceInto(new Float64Array(8), Z_AXIS, p, IDENTITY, 0, 1, 1),
    ).toThrow(/at least 2 samples/);
  });

  it('fills a Float32Array to single precision', () => {
    const p = fromPolar(vec3(0, 0.6, 0.8), 0.9);
    const out = leftActionPlaneTraceInto(new Float32Array(4 * 3), Z_AXIS, p, IDENTITY, 0, 1, 3);
    expect(out[0]).toBeCloseTo(p.w, 6);
  });
});
