import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  conjugationTraceInto,
  extendRange,
  fromPolar,
  inv,
  leftActionTraceInto,
  mul,
  type Quat,
  quat,
  rightActionTraceInto,
  startRange,
  traceSampleCount,
  type Vec3,
  vec3,
  vectorPart,
  wrapAngle,
  Z_AXIS,
} from '../../src/quaternion';
import {
  angle,
  anyQuat,
  PROPERTY_RUNS,
  PROPERTY_TIMEOUT_MS,
  unitQuat,
  unitVec3,
} from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

type TraceInto = (
  out: Float64Array,
  axis: Vec3,
  other: Quat,
  from: number,
  to: number,
  count: number,
) => Float64Array;

const sampleCount = fc.integer({ min: 2, max: 40 });

/** The i-th xyz triplet of a trace buffer. */
function sampleAt(buffer: Float32Array | Float64Array, i: number): Vec3 {
  return vec3(
    buffer[3 * i] ?? Number.NaN,
    buffer[3 * i + 1] ?? Number.NaN,
    buffer[3 * i + 2] ?? Number.NaN,
  );
}

/** The angle of the i-th of `count` evenly spaced samples from `from` to `to`. */
const angleAt = (from: number, to: number, count: number, i: number) =>
  from + ((to - from) * i) / (count - 1);

describe('leftActionTraceInto: vec(qp) as φ runs', () => {
  it('agrees sample by sample with vec(fromPolar(n, φ)·p)', () => {
    fc.assert(
      fc.property(unitVec3, anyQuat, angle, angle, sampleCount, (n, p, from, to, count) => {
        const out = new Float64Array(3 * count);
        expect(leftActionTraceInto(out, n, p, from, to, count)).toBe(out);
        for (let i = 0; i < count; i++) {
          const expected = vectorPart(mul(fromPolar(n, angleAt(from, to, count, i)), p));
          expect(sampleAt(out, i)).toBeVec3CloseTo(expected, 1e-13);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('fills a Float32Array to single precision', () => {
    const p = fromPolar(vec3(1, 2, 3), 0.7);
    const out = leftActionTraceInto(new Float32Array(3 * 5), Z_AXIS, p, 0, Math.PI, 5);
    for (let i = 0; i < 5; i++) {
      const expected = vectorPart(mul(fromPolar(Z_AXIS, angleAt(0, Math.PI, 5, i)), p));
      expect(sampleAt(out, i)).toBeVec3CloseTo(expected, 1e-6);
    }
  });

  it('writes only the first 3·count numbers of a larger buffer', () => {
    const out = new Float64Array(12).fill(42);
    leftActionTraceInto(out, Z_AXIS, quat(1, 0, 0, 0), 0, 1, 3);
    expect(Array.from(out.subarray(9))).toEqual([42, 42, 42]);
    expect(out[0]).not.toBe(42);
  });
});

describe('rightActionTraceInto: vec(qp) as θ runs', () => {
  it('agrees sample by sample with vec(q·fromPolar(m, θ))', () => {
    fc.assert(
      fc.property(anyQuat, unitVec3, angle, angle, sampleCount, (q, m, from, to, count) => {
        const out = new Float64Array(3 * count);
        expect(rightActionTraceInto(out, q, m, from, to, count)).toBe(out);
        for (let i = 0; i < count; i++) {
          const expected = vectorPart(mul(q, fromPolar(m, angleAt(from, to, count, i))));
          expect(sampleAt(out, i)).toBeVec3CloseTo(expected, 1e-13);
        }
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('conjugationTraceInto: vec(q p q⁻¹) as φ runs', () => {
  it('agrees sample by sample with vec(q p q⁻¹) for q = fromPolar(n, φ)', () => {
    fc.assert(
      fc.property(unitVec3, unitQuat, angle, angle, sampleCount, (n, p, from, to, count) => {
        const out = new Float64Array(3 * count);
        expect(conjugationTraceInto(out, n, p, from, to, count)).toBe(out);
        for (let i = 0; i < count; i++) {
          const q = fromPolar(n, angleAt(from, to, count, i));
          expect(sampleAt(out, i)).toBeVec3CloseTo(vectorPart(mul(mul(q, p), inv(q))), 1e-14);
        }
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('the trace functions reject bad sample counts and buffers', () => {
  const traces: [string, TraceInto][] = [
    ['leftActionTraceInto', (out, n, p, a, b, c) => leftActionTraceInto(out, n, p, a, b, c)],
    ['rightActionTraceInto', (out, m, q, a, b, c) => rightActionTraceInto(out, q, m, a, b, c)],
    ['conjugationTraceInto', (out, n, p, a, b, c) => conjugationTraceInto(out, n, p, a, b, c)],
  ];

  it.each(traces)('%s throws a RangeError for count < 2', (_name, trace) => {
    for (const count of [1, 0, -3]) {
      expect(() => trace(new Float64Array(30), Z_AXIS, quat(1, 0, 0, 0), 0, 1, count)).toThrow(
        RangeError,
      );
    }
    expect(() => trace(new Float64Array(30), Z_AXIS, quat(1, 0, 0, 0), 0, 1, 1)).toThrow(
      'A trace needs at least 2 samples and room for 3 numbers each (count 1, buffer 30).',
    );
  });

  it.each(traces)('%s throws a RangeError for a fractional count', (_name, trace) => {
    expect(() => trace(new Float64Array(30), Z_AXIS, quat(1, 0, 0, 0), 0, 1, 2.5)).toThrow(
      RangeError,
    );
  });

  it.each(traces)('%s throws a RangeError when the buffer is too small', (_name, trace) => {
    expect(() => trace(new Float64Array(14), Z_AXIS, quat(1, 0, 0, 0), 0, 1, 5)).toThrow(
      'A trace needs at least 2 samples and room for 3 numbers each (count 5, buffer 14).',
    );
    expect(() => trace(new Float64Array(15), Z_AXIS, quat(1, 0, 0, 0), 0, 1, 5)).not.toThrow();
  });
});

describe('startRange and extendRange', () => {
  it('startRange has seen one angle', () => {
    expect(startRange(0.5)).toEqual({ from: 0.5, to: 0.5, last: 0.5 });
  });

  it('grows either way as the angle moves', () => {
    const up = extendRange(startRange(0), 0.5);
    expect(up).toEqual({ from: 0, to: 0.5, last: 0.5 });
    const down = extendRange(up, -0.25);
    expect(down).toEqual({ from: -0.25, to: 0.5, last: -0.25 });
  });

  it('crosses ±π continuously: from 3 to −3 is a step of 2π − 6 upwards', () => {
    const crossed = extendRange(startRange(3), -3);
    expect(crossed.from).toBe(3);
    expect(crossed.last).toBeCloseTo(2 * Math.PI - 3, 14);
    expect(crossed.to).toBeCloseTo(2 * Math.PI - 3, 14);
    const back = extendRange(crossed, 3);
    expect(back.last).toBeCloseTo(3, 14);
    expect(back.to - back.from).toBeCloseTo(2 * Math.PI - 6, 14);
  });

  it('stops at one full turn', () => {
    let range = startRange(0);
    for (let k = 1; k <= 20; k++) range = extendRange(range, k * 0.5);
    expect(range.to - range.from).toBeCloseTo(2 * Math.PI, 12);
    expect(range.last).toBeCloseTo(10, 12);
    expect(range.to).toBeCloseTo(10, 12);
  });

  it('never spans more than 2π, always holds the last angle, and follows it modulo 2π', () => {
    const steps = fc.array(fc.double({ noNaN: true, min: -3, max: 3 }), { maxLength: 60 });
    fc.assert(
      fc.property(angle, steps, (start, moves) => {
        let range = startRange(start);
        let angleNow = start;
        for (const move of moves) {
          angleNow += move;
          const next = extendRange(range, wrapAngle(angleNow));
          // Steps shorter than π are followed exactly, so the trace stays continuous.
          expect(Math.abs(next.last - range.last - move)).toBeLessThanOrEqual(1e-9);
          range = next;
          expect(range.to - range.from).toBeLessThanOrEqual(2 * Math.PI + 1e-12);
          expect(range.from).toBeLessThanOrEqual(range.last);
          expect(range.last).toBeLessThanOrEqual(range.to);
          expect(Math.abs(wrapAngle(range.last - angleNow))).toBeLessThanOrEqual(1e-9);
        }
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('traceSampleCount', () => {
  it('never asks for more than a full turn holds, however the span rounds', () => {
    const perTurn = 256;
    for (const span of [2 * Math.PI, 2 * Math.PI * (1 + 1e-15), 2 * Math.PI - 1e-15, 7, 100]) {
      expect(traceSampleCount(0.3, 0.3 + span, perTurn)).toBeLessThanOrEqual(perTurn + 1);
    }
    expect(traceSampleCount(1, 1 + 2 * Math.PI, perTurn)).toBe(perTurn + 1);
  });
  it('gives at least 2 samples, in proportion to the span', () => {
    expect(traceSampleCount(0, 0, 256)).toBe(2);
    expect(traceSampleCount(0, Math.PI, 256)).toBe(129);
    expect(traceSampleCount(2, 1, 256)).toBe(2);
  });
});
