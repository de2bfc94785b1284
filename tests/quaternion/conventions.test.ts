import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  asHamiltonActive,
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
  turnsInversely,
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

describe('the Hamilton-active quaternion of a reading (asHamiltonActive)', () => {
  it(
    'turns every vector as the reading’s own sandwich does, in all four readings',
    () => {
      fc.assert(
        fc.property(anyQuat, nonZeroVec3, (q, v) => {
          for (const convention of ['hamilton', 'jpl'] as const)
            for (const sense of ['active', 'passive'] as const) {
              const got = rotateVector(asHamiltonActive(q, convention, sense), v, 'active');
              // Independently: the reading's sandwich spelt out with the core's mul and inv.
              const qInv = inv(q);
              const pv = fromVector(v);
              const [a, b] = sense === 'active' ? [q, qInv] : [qInv, q];
              const want = convention === 'hamilton' ? mul(mul(a, pv), b) : mul(b, mul(pv, a));
              const scale = Math.max(1, Math.hypot(v.x, v.y, v.z));
              expect(Math.abs(got.x - want.x) / scale).toBeLessThan(1e-9);
              expect(Math.abs(got.y - want.y) / scale).toBeLessThan(1e-9);
              expect(Math.abs(got.z - want.z) / scale).toBeLessThan(1e-9);
            }
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('is q under Hamilton active and JPL passive, q⁻¹ under the other two', () => {
    expect(turnsInversely('hamilton', 'active')).toBe(false);
    expect(turnsInversely('jpl', 'passive')).toBe(false);
    expect(turnsInversely('jpl', 'active')).toBe(true);
    expect(turnsInversely('hamilton', 'passive')).toBe(true);
    const q = quat(0.927, 0.1, 0.2, 0.3);
    expect(asHamiltonActive(q, 'hamilton', 'active')).toBe(q);
    const n = 0.927 ** 2 + 0.01 + 0.04 + 0.09;
    const qi = asHamiltonActive(q, 'jpl', 'active');
    expect([qi.w, qi.x, qi.y, qi.z].map((c) => c * n)).toEqual(
      [0.927, -0.1, -0.2, -0.3].map((c) => expect.closeTo(c, 12)),
    );
    expect(() => asHamiltonActive(quat(0, 0, 0, 0), 'jpl', 'active')).toThrow(RangeError);
  });
});
