import fc from 'fast-check';
import { Euler, Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import {
  EULER_ORDERS,
  type EulerFrame,
  type EulerOrder,
  fromAxisAngle,
  fromEuler,
  GIMBAL_LOCK,
  isProperEuler,
  mul,
  PROPER_EULER_ORDERS,
  quat,
  rotate,
  TAIT_BRYAN_ORDERS,
  toEuler,
  toEulerXYZ,
  type Vec3,
  vec3,
} from '../../src/quaternion';
import { anyQuat, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitQuat } from '../arbitraries';

const frames: EulerFrame[] = ['intrinsic', 'extrinsic'];
const order = fc.constantFrom(...EULER_ORDERS);
const frame = fc.constantFrom(...frames);
const turn = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const BASIS: Record<string, Vec3> = { X: vec3(1, 0, 0), Y: vec3(0, 1, 0), Z: vec3(0, 0, 1) };
const axisOf = (o: EulerOrder, k: 0 | 1 | 2): Vec3 => BASIS[o[k] as string] ?? vec3(0, 0, 1);
/** Radians apart on the circle (so that π and −π are 0 apart). */
const circleGap = (a: number, b: number) => Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));

describe('Euler → quaternion, by its definition', () => {
  it('intrinsic: turn about the first axis, then about the second as it now points, then the third', () => {
    fc.assert(
      fc.property(order, turn, turn, turn, (o, a, b, c) => {
        const first = fromAxisAngle(axisOf(o, 0), a);
        // The second axis after the first turn, the third after the first two.
        const second = mul(fromAxisAngle(rotate(first, axisOf(o, 1)), b), first);
        const third = mul(fromAxisAngle(rotate(second, axisOf(o, 2)), c), second);
        expect(fromEuler({ order: o, frame: 'intrinsic', angles: [a, b, c] })).toEqualQuat(
          third,
          1e-12,
        );
      }),
      PROPERTY_RUNS,
    );
  });

  it('extrinsic: turn about the fixed world axes, in the order of the letters', () => {
    fc.assert(
      fc.property(order, turn, turn, turn, (o, a, b, c) => {
        const q = fromEuler({ order: o, frame: 'extrinsic', angles: [a, b, c] });
        const v = vec3(0.3, -0.5, 0.8);
        const stepwise = rotate(
          fromAxisAngle(axisOf(o, 2), c),
          rotate(fromAxisAngle(axisOf(o, 1), b), rotate(fromAxisAngle(axisOf(o, 0), a), v)),
        );
        expect(rotate(q, v)).toBeVec3CloseTo(stepwise, 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('extrinsic abc with angles (α, β, γ) is intrinsic cba with (γ, β, α)', () => {
    fc.assert(
      fc.property(order, turn, turn, turn, (o, a, b, c) => {
        const back = `${o[2]}${o[1]}${o[0]}` as EulerOrder;
        expect(fromEuler({ order: o, frame: 'extrinsic', angles: [a, b, c] })).toEqualQuat(
          fromEuler({ order: back, frame: 'intrinsic', angles: [c, b, a] }),
          1e-15,
        );
      }),
      PROPERTY_RUNS,
    );
  });

  it('yaw 90° in aerospace ZYX turns the nose from x to y', () => {
    const q = fromEuler({ order: 'ZYX', frame: 'intrinsic', angles: [Math.PI / 2, 0, 0] });
    expect(rotate(q, vec3(1, 0, 0))).toBeVec3CloseTo(vec3(0, 1, 0), 1e-15);
  });

  it('refuses angles that are not finite', () => {
    expect(() =>
      fromEuler({ order: 'XYZ', frame: 'intrinsic', angles: [0, Number.NaN, 0] }),
    ).toThrow(RangeError);
  });
});

describe('quaternion → Euler, away from the lock', () => {
  it(
    'q → Euler → q gives ±q back, in every order and frame',
    () => {
      fc.assert(
        fc.property(unitQuat, order, frame, (q, o, f) => {
          const read = toEuler(q, o, f);
          fc.pre(read.lockedAngle === null);
          expect(fromEuler(read)).toBeQuatCloseTo(q, 1e-12);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'angles inside the stated ranges come back as they were',
    () => {
      const middleTB = fc.double({
        min: -Math.PI / 2 + 1e-3,
        max: Math.PI / 2 - 1e-3,
        noNaN: true,
      });
      const middleProper = fc.double({ min: 1e-3, max: Math.PI - 1e-3, noNaN: true });
      fc.assert(
        fc.property(order, frame, turn, middleTB, middleProper, turn, (o, f, a, tb, pr, c) => {
          const angles: [number, number, number] = [a, isProperEuler(o) ? pr : tb, c];
          const read = toEuler(fromEuler({ order: o, frame: f, angles }), o, f);
          expect(read.lockedAngle).toBeNull();
          for (const k of [0, 1, 2] as const) {
            expect(circleGap(read.angles[k], angles[k])).toBeLessThan(1e-11);
          }
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('every reading lies in its branch, and is finite even for a non-unit q', () => {
    fc.assert(
      fc.property(anyQuat, order, frame, (q, o, f) => {
        const [a, b, c] = toEuler(q, o, f).angles;
        for (const x of [a, c]) {
          expect(x).toBeGreaterThan(-Math.PI);
          expect(x).toBeLessThanOrEqual(Math.PI);
        }
        const [low, high] = isProperEuler(o) ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
        expect(b).toBeGreaterThanOrEqual(low);
        expect(b).toBeLessThanOrEqual(high);
      }),
      PROPERTY_RUNS,
    );
  });

  it('the sign and the size of q do not matter', () => {
    const q = quat(0.927, 0.1, 0.2, 0.3);
    const minusTwice = quat(-1.854, -0.2, -0.4, -0.6);
    for (const o of EULER_ORDERS) {
      const a = toEuler(q, o, 'intrinsic').angles;
      const b = toEuler(minusTwice, o, 'intrinsic').angles;
      for (const k of [0, 1, 2] as const) expect(circleGap(a[k], b[k])).toBeLessThan(1e-15);
    }
  });

  it('a huge or a tiny q reads as its direction, without overflow', () => {
    const huge = toEuler(quat(1e308, 1e308, 0, 0), 'XYZ', 'intrinsic');
    expect(huge.angles[0]).toBeCloseTo(Math.PI / 2, 15);
    const tiny = toEuler(quat(0, 0, 5e-324, 0), 'ZYZ', 'intrinsic');
    expect(tiny.angles.every(Number.isFinite)).toBe(true);
    expect(fromEuler(tiny)).toBeQuatCloseTo(quat(0, 0, 1, 0), 1e-15);
  });

  it('the zero quaternion has no orientation and is refused', () => {
    expect(() => toEuler(quat(0, 0, 0, 0), 'ZYX', 'intrinsic')).toThrow(/non-zero/);
  });
});

describe("three.js's six orders (all intrinsic)", () => {
  /** three's Euler keeps x, y, z by axis; ours lists them in the order's letters. */
  const byAxis = (o: EulerOrder, angles: readonly number[]) => {
    const value = (letter: string) => angles[o.indexOf(letter)] ?? Number.NaN;
    return [value('X'), value('Y'), value('Z')] as const;
  };

  it('fromEuler equals Quaternion.setFromEuler to 1e−12', () => {
    fc.assert(
      fc.property(fc.constantFrom(...TAIT_BRYAN_ORDERS), turn, turn, turn, (o, a, b, c) => {
        const [x, y, z] = byAxis(o, [a, b, c]);
        const three = new Quaternion().setFromEuler(new Euler(x, y, z, o));
        expect(fromEuler({ order: o, frame: 'intrinsic', angles: [a, b, c] })).toEqualQuat(
          quat(three.w, three.x, three.y, three.z),
          1e-12,
        );
      }),
      PROPERTY_RUNS,
    );
  });

  it('toEuler equals Euler.setFromQuaternion to 1e−12 (away from its lock zone)', () => {
    fc.assert(
      fc.property(unitQuat, fc.constantFrom(...TAIT_BRYAN_ORDERS), (q, o) => {
        const ours = toEuler(q, o, 'intrinsic');
        // three's asin loses digits next to ±90°; stay where its middle sine is below 0.999.
        fc.pre(Math.cos(ours.angles[1]) > 0.045);
        const three = new Euler().setFromQuaternion(new Quaternion(q.x, q.y, q.z, q.w), o);
        const [x, y, z] = byAxis(o, ours.angles);
        // On the circle: three may say −π where we say π, the same angle.
        expect(circleGap(x, three.x)).toBeLessThan(1e-12);
        expect(circleGap(y, three.y)).toBeLessThan(1e-12);
        expect(circleGap(z, three.z)).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe("the slerp chapter's toEulerXYZ", () => {
  it('reads the same angles as toEuler XYZ intrinsic, away from the lock', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const general = toEuler(q, 'XYZ', 'intrinsic');
        fc.pre(Math.cos(general.angles[1]) > 0.045);
        const xyz = toEulerXYZ(q);
        expect(circleGap(xyz.x, general.angles[0])).toBeLessThan(1e-12);
        expect(circleGap(xyz.y, general.angles[1])).toBeLessThan(1e-12);
        expect(circleGap(xyz.z, general.angles[2])).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('gimbal lock', () => {
  const locks = [
    ...TAIT_BRYAN_ORDERS.flatMap((o) => [
      { o, middle: Math.PI / 2 },
      { o, middle: -Math.PI / 2 },
    ]),
    ...PROPER_EULER_ORDERS.flatMap((o) => [
      { o, middle: 0 },
      { o, middle: Math.PI },
    ]),
  ];

  it('at exactly ±90° (Tait–Bryan) and 0°/180° (proper) the reading is finite, flagged, and rebuilds the rotation', () => {
    fc.assert(
      fc.property(fc.constantFrom(...locks), frame, turn, turn, ({ o, middle }, f, a, c) => {
        const q = fromEuler({ order: o, frame: f, angles: [a, middle, c] });
        const read = toEuler(q, o, f);
        const zeroed = f === 'intrinsic' ? 2 : 0;
        expect(read.lockedAngle).toBe(zeroed);
        expect(read.angles[zeroed]).toBe(0);
        expect(read.angles.every(Number.isFinite)).toBe(true);
        expect(circleGap(read.angles[1], middle)).toBeLessThan(1e-12);
        expect(read.distanceToLock).toBeLessThan(1e-12);
        expect(fromEuler(read)).toBeQuatCloseTo(q, 1e-12);
        // What is still determined is the input's own sum or difference.
        const combination = read.lockedCombination;
        expect(combination).not.toBeNull();
        if (combination) {
          expect(circleGap(a + combination.sign * c, combination.value)).toBeLessThan(1e-12);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('away from the lock nothing is flagged', () => {
    const q = fromEuler({ order: 'ZXZ', frame: 'extrinsic', angles: [0.3, 1, -2] });
    const read = toEuler(q, 'ZXZ', 'extrinsic');
    expect(read.lockedAngle).toBeNull();
    expect(read.lockedCombination).toBeNull();
    expect(read.distanceToLock).toBeCloseTo(1, 12);
  });

  it('pitch 90° in ZYX: only yaw − roll is defined, and it all goes into yaw', () => {
    const q = fromEuler({ order: 'ZYX', frame: 'intrinsic', angles: [0.5, Math.PI / 2, 0.2] });
    const read = toEuler(q, 'ZYX', 'intrinsic');
    expect(read.angles[0]).toBeCloseTo(0.3, 12);
    expect(read.angles[2]).toBe(0);
    expect(read.lockedCombination?.sign).toBe(-1);
  });

  it('just inside the tolerance it is flagged and close; just outside it is exact and not', () => {
    const inside = Math.PI / 2 - GIMBAL_LOCK / 10;
    const outside = Math.PI / 2 - GIMBAL_LOCK * 10;
    for (const o of TAIT_BRYAN_ORDERS) {
      const qIn = fromEuler({ order: o, frame: 'intrinsic', angles: [0.7, inside, -1.1] });
      const readIn = toEuler(qIn, o, 'intrinsic');
      expect(readIn.lockedAngle).toBe(2);
      expect(fromEuler(readIn)).toBeQuatCloseTo(qIn, 2 * GIMBAL_LOCK);
      const qOut = fromEuler({ order: o, frame: 'intrinsic', angles: [0.7, outside, -1.1] });
      const readOut = toEuler(qOut, o, 'intrinsic');
      expect(readOut.lockedAngle).toBeNull();
      expect(fromEuler(readOut)).toBeQuatCloseTo(qOut, 1e-14);
    }
  });
});
