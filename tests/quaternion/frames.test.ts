import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  absComplex,
  argComplex,
  fromAxisAngle,
  fromPolar,
  IDENTITY,
  inv,
  length,
  mul,
  neg,
  norm,
  type Quat,
  quat,
  type SpecialFrame,
  scale,
  specialFrame,
  splitTwoPlusTwo,
  turnQuat,
  vec3,
  vectorPart,
  WORLD_FRAME,
  wrapAngle,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
} from '../../src/quaternion';
import { anyQuat, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitQuat, unitVec3 } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

/** A quaternion angle whose sine is not small, so that the vector part has a direction. */
const offAxisAngle = fc.double({ noNaN: true, min: 0.01, max: Math.PI - 0.01 });

const AXES = { y: Y_AXIS, x: X_AXIS, z: Z_AXIS } as const;

/** R q R⁻¹ computed with full products, independently of the frame code. */
const conjugate = (r: Quat, q: Quat) => mul(mul(r, q), inv(r));

function numbersOf(frame: SpecialFrame): number[] {
  const quats = [frame.rotation, frame.q, frame.p, ...frame.steps.map((s) => s.rotation)];
  return [...quats.flatMap((q) => [q.w, q.x, q.y, q.z]), ...frame.steps.map((s) => s.angle)];
}

/**
 * specialFrame counts a component as zero below 1e−12 of its vector's length and then writes
 * it as an exact 0, so R q R⁻¹ matches the returned q to that, not just to rounding.
 */
const DEGENERATE = 1e-12;

/** Every promise of specialFrame(q, p), for any q and p. */
function expectValidFrame(q: Quat, p: Quat, frame: SpecialFrame): void {
  const tolerance = 2 * DEGENERATE * (1 + norm(q) + norm(p));
  expect(numbersOf(frame).every(Number.isFinite), 'all numbers finite').toBe(true);
  expect(frame.q.x).toBe(0);
  expect(frame.q.y).toBe(0);
  expect(frame.q.z).toBeGreaterThanOrEqual(0);
  expect(frame.p.x).toBe(0);
  expect(frame.p.y).toBeGreaterThanOrEqual(0);
  expect(frame.q.w).toBe(q.w);
  expect(frame.p.w).toBe(p.w);
  expect(Math.abs(norm(frame.rotation) - 1)).toBeLessThanOrEqual(1e-15);
  expect(conjugate(frame.rotation, q)).toEqualQuat(frame.q, tolerance);
  expect(conjugate(frame.rotation, p)).toEqualQuat(frame.p, tolerance);
  // The frame commutes with the product (6.13–6.15): R (qp) R⁻¹ = (R q R⁻¹)(R p R⁻¹).
  const productTolerance = 4 * DEGENERATE * (1 + norm(q) * norm(p));
  expect(conjugate(frame.rotation, mul(q, p))).toEqualQuat(mul(frame.q, frame.p), productTolerance);
  // The turns are made about y, then x, then z, and R = R_z R_x R_y.
  expect(frame.steps.map((s) => s.about)).toEqual(['y', 'x', 'z']);
  for (const s of frame.steps) {
    expect(s.rotation).toEqualQuat(fromAxisAngle(AXES[s.about], s.angle), 0);
  }
  const [first, second, third] = frame.steps;
  const composed = mul(third.rotation, mul(second.rotation, first.rotation));
  expect(composed).toEqualQuat(frame.rotation, 1e-15);
}

describe('specialFrame(q, p): q along +z, p with no x-component (§6)', () => {
  it('turns q = cos 0.5 + (1, 1, 1)/√3 sin 0.5 onto +z', () => {
    const q = fromPolar(vec3(1, 1, 1), 0.5);
    const p = fromPolar(vec3(1, 0, 0), 0.3);
    const frame = specialFrame(q, p);
    expectValidFrame(q, p, frame);
    expect(frame.q).toEqualQuat(quat(Math.cos(0.5), 0, 0, Math.sin(0.5)), 1e-15);
    expect(frame.qAxisUndefined).toBe(false);
    expect(frame.pOnAxis).toBe(false);
  });

  it('keeps every promise for any unit q and p', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (q, p) => {
        expectValidFrame(q, p, specialFrame(q, p));
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps every promise for quaternions that are not unit too', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (q, p) => {
        const frame = specialFrame(q, p);
        expectValidFrame(q, p, frame);
        const tolerance = 1e-14 * (norm(q) + norm(p));
        expect(Math.abs(frame.q.z - length(vectorPart(q)))).toBeLessThanOrEqual(tolerance);
        expect(Math.abs(length(vectorPart(frame.p)) - length(vectorPart(p)))).toBeLessThanOrEqual(
          tolerance,
        );
      }),
      PROPERTY_RUNS,
    );
  });

  it('in q’s frame, left multiplication by q turns both 2+2 planes of p by +φ (6.18)', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (q, p) => {
        const { q: qf, p: pf } = specialFrame(q, p);
        const phi = Math.atan2(qf.z, qf.w);
        const before = splitTwoPlusTwo(pf);
        const product = mul(qf, pf);
        const after = splitTwoPlusTwo(product);
        for (const plane of ['wz', 'xy'] as const) {
          const modulus = absComplex(before[plane]);
          expect(Math.abs(absComplex(after[plane]) - modulus), plane).toBeLessThanOrEqual(1e-14);
          // The argument of a (nearly) zero complex number means nothing; skip it there.
          if (modulus > 1e-6) {
            const turn = wrapAngle(argComplex(after[plane]) - argComplex(before[plane]) - phi);
            expect(Math.abs(turn), plane).toBeLessThanOrEqual(1e-8);
          }
        }
        // The explicit form (6.18): the (x, y) part of qp is j p₂ e^{−kφ} = −i p₂ sin φ + j p₂ cos φ.
        expect(product.x).toBeCloseTo(-pf.y * Math.sin(phi), 14);
        expect(product.y).toBeCloseTo(pf.y * Math.cos(phi), 14);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('specialFrame in degenerate cases', () => {
  it.each([
    ['q = 1', IDENTITY],
    ['q = −1', quat(-1, 0, 0, 0)],
    ['q = 2', quat(2, 0, 0, 0)],
  ])('%s has no axis: qAxisUndefined, and the first two turns are the identity', (_n, q) => {
    const p = fromPolar(vec3(1, 2, 3), 0.8);
    const frame = specialFrame(q, p);
    expect(frame.qAxisUndefined).toBe(true);
    for (const s of [frame.steps[0], frame.steps[1]]) {
      expect(s.angle).toBe(0);
      expect(s.rotation).toEqualQuat(IDENTITY, 0);
    }
    expect(frame.q).toEqualQuat(quat(q.w, 0, 0, 0), 0);
    expectValidFrame(q, p, frame);
  });

  it('p along q’s axis, either way round, sets pOnAxis and leaves the third turn at 0', () => {
    fc.assert(
      fc.property(
        unitVec3,
        offAxisAngle,
        offAxisAngle,
        fc.boolean(),
        (n, phi, theta, antiparallel) => {
          const q = fromPolar(n, phi);
          const p = fromPolar(antiparallel ? scale(n, -1) : n, theta);
          const frame = specialFrame(q, p);
          expect(frame.pOnAxis).toBe(true);
          expect(frame.steps[2].angle).toBe(0);
          expect(frame.p.y).toBe(0);
          expectValidFrame(q, p, frame);
        },
      ),
      PROPERTY_RUNS,
    );
  });

  it('p = ±1 has no vector part to turn: pOnAxis', () => {
    const q = fromPolar(vec3(1, 2, 3), 0.8);
    for (const p of [IDENTITY, quat(-1, 0, 0, 0)]) {
      const frame = specialFrame(q, p);
      expect(frame.pOnAxis).toBe(true);
      expect(frame.steps[2].angle).toBe(0);
      expectValidFrame(q, p, frame);
    }
  });

  it('q along ±y needs no turn about y', () => {
    const p = fromPolar(vec3(1, -1, 2), 0.4);
    for (const axis of [Y_AXIS, vec3(0, -1, 0)]) {
      const q = fromPolar(axis, 0.6);
      const frame = specialFrame(q, p);
      expect(frame.steps[0].angle).toBe(0);
      expect(frame.q).toEqualQuat(quat(Math.cos(0.6), 0, 0, Math.sin(0.6)), 1e-15);
      expectValidFrame(q, p, frame);
    }
  });

  it('q along −z is turned over onto +z', () => {
    const q = fromPolar(vec3(0, 0, -1), 0.6);
    const frame = specialFrame(q, fromPolar(X_AXIS, 0.2));
    expect(frame.q).toEqualQuat(quat(Math.cos(0.6), 0, 0, Math.sin(0.6)), 1e-15);
    expectValidFrame(q, fromPolar(X_AXIS, 0.2), frame);
  });

  it('q = p = 1 gives the identity frame, all finite', () => {
    const frame = specialFrame(IDENTITY, IDENTITY);
    expect(frame.qAxisUndefined).toBe(true);
    expect(frame.pOnAxis).toBe(true);
    expect(frame.rotation).toEqualQuat(IDENTITY, 0);
    expectValidFrame(IDENTITY, IDENTITY, frame);
  });

  it('a q with negative scalar part still lies along +z, keeping its w', () => {
    const q = fromPolar(vec3(2, -1, 1), 1.1);
    const p = fromPolar(vec3(0, 1, 1), 0.3);
    expectValidFrame(neg(q), p, specialFrame(neg(q), p));
  });
});

describe('turnQuat(R, q) = R q R⁻¹', () => {
  it('agrees with the full product, keeping the scalar part exactly', () => {
    fc.assert(
      fc.property(unitQuat, anyQuat, (r, q) => {
        const turned = turnQuat(r, q);
        expect(turned.w).toBe(q.w);
        expect(turned).toEqualQuat(conjugate(r, q), 1e-13 * norm(q));
      }),
      PROPERTY_RUNS,
    );
  });

  it('commutes with products: turn(R, ab) = turn(R, a) turn(R, b) (6.13–6.15)', () => {
    fc.assert(
      fc.property(unitQuat, anyQuat, anyQuat, (r, a, b) => {
        const tolerance = 1e-13 * norm(a) * norm(b);
        expect(turnQuat(r, mul(a, b))).toEqualQuat(mul(turnQuat(r, a), turnQuat(r, b)), tolerance);
      }),
      PROPERTY_RUNS,
    );
  });

  it('a quarter turn about z takes i to j', () => {
    expect(turnQuat(fromAxisAngle(Z_AXIS, Math.PI / 2), quat(0, 1, 0, 0))).toEqualQuat(
      quat(0, 0, 1, 0),
      1e-15,
    );
  });
});

describe('WORLD_FRAME', () => {
  it('is the identity rotation', () => {
    expect(WORLD_FRAME).toEqualQuat(IDENTITY, 0);
  });
});
