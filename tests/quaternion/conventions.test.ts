import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  type ComponentOrder,
  conj,
  fromComponents,
  fromVector,
  inv,
  mul,
  product,
  quat,
  reorder,
  rotate,
  rotateVector,
  sandwich,
  toComponents,
  unitProductIn,
} from '../../src/quaternion';
import { anyQuat, nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitQuat } from '../arbitraries';

const orders: ComponentOrder[] = ['wxyz', 'xyzw'];
const finite = fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e6, max: 1e6 });
const four = fc.tuple(finite, finite, finite, finite);

describe('component order: reading and writing four numbers', () => {
  it('w-first lists (w, x, y, z) and w-last lists (x, y, z, w)', () => {
    const q = quat(0.927, 0.1, 0.2, 0.3);
    expect(toComponents(q, 'wxyz')).toEqual([0.927, 0.1, 0.2, 0.3]);
    expect(toComponents(q, 'xyzw')).toEqual([0.1, 0.2, 0.3, 0.927]);
    // three.js's Quaternion(0.1, 0.2, 0.3, 0.927) has w = 0.927.
    expect(fromComponents([0.1, 0.2, 0.3, 0.927], 'xyzw')).toEqual(q);
  });

  it('writing then reading in one order gives the same quaternion, exactly', () => {
    fc.assert(
      fc.property(anyQuat, fc.constantFrom(...orders), (q, order) => {
        expect(fromComponents(toComponents(q, order), order)).toEqual(q);
      }),
      PROPERTY_RUNS,
    );
  });

  it('switching the order and back round-trips, and switching moves w to the other end', () => {
    fc.assert(
      fc.property(four, (c) => {
        const swapped = reorder(c, 'wxyz', 'xyzw');
        expect(swapped).toEqual([c[1], c[2], c[3], c[0]]);
        expect(reorder(swapped, 'xyzw', 'wxyz')).toEqual(c);
        expect(reorder(c, 'xyzw', 'xyzw')).toEqual(c);
      }),
      PROPERTY_RUNS,
    );
  });

  it('refuses anything but four finite numbers, with a message', () => {
    expect(() => fromComponents([1, 2, 3], 'wxyz')).toThrow(/exactly four finite numbers/);
    expect(() => fromComponents([1, 2, 3, Number.NaN], 'xyzw')).toThrow(RangeError);
  });
});

describe('product conventions: Hamilton and JPL', () => {
  it('i·j = k under Hamilton and i ⊗ j = −k under JPL; the whole table flips sign off the diagonal', () => {
    expect(unitProductIn('i', 'j', 'hamilton')).toEqual({ sign: 1, unit: 'k' });
    expect(unitProductIn('i', 'j', 'jpl')).toEqual({ sign: -1, unit: 'k' });
    expect(unitProductIn('j', 'k', 'jpl')).toEqual({ sign: -1, unit: 'i' });
    expect(unitProductIn('k', 'i', 'jpl')).toEqual({ sign: -1, unit: 'j' });
    expect(unitProductIn('i', 'i', 'jpl')).toEqual({ sign: -1, unit: '1' });
    expect(unitProductIn('1', 'k', 'jpl')).toEqual({ sign: 1, unit: 'k' });
    const i = quat(0, 1, 0, 0);
    const j = quat(0, 0, 1, 0);
    expect(product(i, j, 'jpl')).toEqual(quat(0, 0, 0, -1));
  });

  it(
    'JPL is associative',
    () => {
      fc.assert(
        fc.property(unitQuat, unitQuat, unitQuat, (a, b, c) => {
          const left = product(product(a, b, 'jpl'), c, 'jpl');
          const right = product(a, product(b, c, 'jpl'), 'jpl');
          expect(left).toEqualQuat(right, 1e-12);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it("JPL's a ⊗ b is Hamilton's b a, and Hamilton's product is mul", () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        expect(product(a, b, 'jpl')).toEqual(mul(b, a));
        expect(product(a, b, 'hamilton')).toEqual(mul(a, b));
      }),
      PROPERTY_RUNS,
    );
  });

  it('under JPL, q ⊗ p ⊗ q⁻¹ is what Hamilton calls q⁻¹ p q', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (q, p) => {
        expect(sandwich(q, p, 'active', 'jpl')).toEqualQuat(sandwich(q, p, 'passive'), 1e-9);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('active and passive rotation', () => {
  it('active is q v q⁻¹: it agrees with rotate', () => {
    fc.assert(
      fc.property(unitQuat, nonZeroVec3, (q, v) => {
        expect(rotateVector(q, v, 'active')).toBeVec3CloseTo(rotate(q, v), 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('passive is active with q⁻¹, and undoes active', () => {
    fc.assert(
      fc.property(anyQuat, nonZeroVec3, (q, v) => {
        expect(rotateVector(q, v, 'passive')).toBeVec3CloseTo(
          rotateVector(inv(q), v, 'active'),
          1e-9,
        );
        const there = rotateVector(q, v, 'active');
        expect(rotateVector(q, there, 'passive')).toBeVec3CloseTo(v, 1e-9);
      }),
      PROPERTY_RUNS,
    );
  });

  it('a quarter turn about z: active takes x to y, passive takes x to −y', () => {
    const q = quat(Math.SQRT1_2, 0, 0, Math.SQRT1_2);
    expect(rotateVector(q, { x: 1, y: 0, z: 0 }, 'active')).toBeVec3CloseTo(
      { x: 0, y: 1, z: 0 },
      1e-15,
    );
    expect(rotateVector(q, { x: 1, y: 0, z: 0 }, 'passive')).toBeVec3CloseTo(
      { x: 0, y: -1, z: 0 },
      1e-15,
    );
    // For a unit q the passive sandwich uses q̄ on the left.
    expect(sandwich(q, fromVector({ x: 1, y: 0, z: 0 }), 'passive')).toEqualQuat(
      mul(mul(conj(q), fromVector({ x: 1, y: 0, z: 0 })), q),
      1e-15,
    );
  });

  it('the zero quaternion has no inverse and is refused', () => {
    expect(() => rotateVector(quat(0, 0, 0, 0), { x: 1, y: 0, z: 0 }, 'passive')).toThrow(
      RangeError,
    );
  });
});
