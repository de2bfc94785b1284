import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  applyMatrix3,
  axisAngleMatrix,
  type Derived,
  derive,
  distanceToAxis,
  dot,
  fromPolar,
  type GeometryParams,
  inv,
  length,
  mul,
  neg,
  normalizeVec3,
  perpendicularPart,
  rotate,
  turnQuat,
  type Vec3,
  vec3,
  vectorPart,
  X_AXIS,
  Z_AXIS,
  ZERO3,
} from '../../src/quaternion';
import { angle, nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

const params: fc.Arbitrary<GeometryParams> = fc.record({
  n: nonZeroVec3,
  phi: angle,
  m: nonZeroVec3,
  theta: angle,
});

/** Angles at which to sample a whole turn of a slider. */
const SWEEP = Array.from({ length: 24 }, (_, i) => (i * 2 * Math.PI) / 24);

/** Expects the part of r perpendicular to n to be vec p⊥n turned by `a` about n. */
function expectPerpendicularTurned(d: Derived, r: { x: number; y: number; z: number }, a: number) {
  const turned = applyMatrix3(axisAngleMatrix(d.n, a), perpendicularPart(vectorPart(d.p), d.n));
  expect(perpendicularPart(r, d.n)).toBeVec3CloseTo(turned, 1e-14);
}

/** R turns `axis` onto +z and `other` into the yz-plane with y ≥ 0. */
function expectAligns(rotation: Derived['qFrame']['rotation'], axis: Vec3, other: Vec3) {
  expect(rotate(rotation, axis)).toBeVec3CloseTo(Z_AXIS, 1e-12);
  const turnedOther = rotate(rotation, other);
  expect(Math.abs(turnedOther.x)).toBeLessThanOrEqual(1e-11);
  expect(turnedOther.y).toBeGreaterThanOrEqual(-1e-11);
}

describe('derive(params): q, p and their products', () => {
  it('builds q = cos φ + n sin φ and p = cos θ + m sin θ from unnormalised axes', () => {
    const d = derive({ n: vec3(0, 0, 5), phi: 0.4, m: vec3(2, 0, 0), theta: 1.2 });
    expect(d.n).toBeVec3CloseTo(Z_AXIS, 0);
    expect(d.m).toBeVec3CloseTo(X_AXIS, 0);
    expect(d.q).toEqualQuat({ w: Math.cos(0.4), x: 0, y: 0, z: Math.sin(0.4) }, 1e-16);
    expect(d.p).toEqualQuat({ w: Math.cos(1.2), x: Math.sin(1.2), y: 0, z: 0 }, 1e-16);
  });

  it('returns the unit axes, q, p, q⁻¹ and the product qp', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const q = fromPolar(input.n, input.phi);
        const p = fromPolar(input.m, input.theta);
        expect(d.n).toBeVec3CloseTo(normalizeVec3(input.n), 1e-15);
        expect(d.m).toBeVec3CloseTo(normalizeVec3(input.m), 1e-15);
        expect(d.q).toEqualQuat(q, 1e-15);
        expect(d.p).toEqualQuat(p, 1e-15);
        expect(d.qp).toEqualQuat(mul(q, p), 1e-14);
        expect(d.qInv).toEqualQuat(inv(q), 1e-15);
        expect(mul(d.q, d.qInv)).toEqualQuat({ w: 1, x: 0, y: 0, z: 0 }, 1e-15);
      }),
      PROPERTY_RUNS,
    );
  });

  it('−q rotates like q but gives a different product: (−q)p = −(qp)', () => {
    fc.assert(
      fc.property(params, nonZeroVec3, (input, v) => {
        const d = derive(input);
        expect(d.negQ).toEqualQuat(neg(d.q), 0);
        expect(d.negQp).toEqualQuat(neg(d.qp), 1e-15);
        expect(rotate(d.negQ, v)).toBeVec3CloseTo(rotate(d.q, v), 1e-13 * length(v));
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('derive(params): the steps of conjugation and the cone (geometry 4)', () => {
  it('p q⁻¹ turns vec p⊥n by +φ, and q(p q⁻¹) = q p q⁻¹ by 2φ', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        expect(d.pqInv).toEqualQuat(mul(d.p, inv(d.q)), 1e-15);
        expectPerpendicularTurned(d, vectorPart(d.pqInv), input.phi);
        expect(d.qpqInv.w).toBeCloseTo(d.p.w, 14);
        expectPerpendicularTurned(d, vectorPart(d.qpqInv), 2 * input.phi);
      }),
      PROPERTY_RUNS,
    );
  });

  it('q⁻¹ p turns vec p⊥n by −φ, and q⁻¹ p q by −2φ', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        expectPerpendicularTurned(d, vectorPart(d.qInvP), -input.phi);
        expect(d.qInvPq.w).toBeCloseTo(d.p.w, 14);
        expectPerpendicularTurned(d, vectorPart(d.qInvPq), -2 * input.phi);
      }),
      PROPERTY_RUNS,
    );
  });

  it('the tip of q p q⁻¹ runs on the circle of the cone about n', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const vp = vectorPart(d.p);
        expect(d.cone.axis).toEqual(d.n);
        expect(d.cone.radius).toBeCloseTo(distanceToAxis(vp, d.n), 15);
        expect(d.cone.height).toBeCloseTo(dot(vp, d.n), 15);
        for (const phi of SWEEP) {
          const tip = vectorPart(derive({ ...input, phi }).qpqInv);
          expect(distanceToAxis(tip, d.n)).toBeCloseTo(d.cone.radius, 14);
          expect(dot(tip, d.n)).toBeCloseTo(d.cone.height, 14);
        }
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('derive(params): the cylinders (geometries 1–3)', () => {
  it('puts qp on both cylinders at once (reciprocity)', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        expect(d.leftCylinder.axis).toEqual(d.n);
        expect(d.rightCylinder.axis).toEqual(d.m);
        expect(d.leftCylinder.radius).toBeCloseTo(distanceToAxis(vectorPart(d.p), d.n), 14);
        expect(d.rightCylinder.radius).toBeCloseTo(distanceToAxis(vectorPart(d.q), d.m), 14);
        expect(d.qpDistanceToN).toBeCloseTo(d.leftCylinder.radius, 14);
        expect(d.qpDistanceToM).toBeCloseTo(d.rightCylinder.radius, 14);
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps qp on the left cylinder, inside its height, as φ runs a whole turn', () => {
    fc.assert(
      fc.property(params, (input) => {
        const { leftCylinder } = derive(input);
        for (const phi of SWEEP) {
          const moved = derive({ ...input, phi });
          expect(moved.qpDistanceToN).toBeCloseTo(leftCylinder.radius, 14);
          const along = dot(vectorPart(moved.qp), leftCylinder.axis);
          expect(Math.abs(along)).toBeLessThanOrEqual(leftCylinder.halfHeight);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps qp on the right cylinder, inside its height, as θ runs a whole turn', () => {
    fc.assert(
      fc.property(params, (input) => {
        const { rightCylinder } = derive(input);
        for (const theta of SWEEP) {
          const moved = derive({ ...input, theta });
          expect(moved.qpDistanceToM).toBeCloseTo(rightCylinder.radius, 14);
          const along = dot(vectorPart(moved.qp), rightCylinder.axis);
          expect(Math.abs(along)).toBeLessThanOrEqual(rightCylinder.halfHeight);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('shrinks the left cylinder to its axis when p lies along n', () => {
    const d = derive({ n: vec3(1, 1, 0), phi: 0.3, m: vec3(2, 2, 0), theta: 0.9 });
    expect(d.leftCylinder.radius).toBeLessThanOrEqual(1e-15);
    expect(d.leftCylinder.halfHeight).toBeGreaterThan(length(vectorPart(d.qp)));
  });
});

describe('derive(params): the special frames (§6)', () => {
  it('q’s frame puts n along +z and m in the yz-plane, so q becomes e^{kφ}', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        expectAligns(d.qFrame.rotation, d.n, d.m);
        expect(turnQuat(d.qFrame.rotation, d.q)).toEqualQuat(fromPolar(Z_AXIS, input.phi), 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('p’s frame puts m along +z and n in the yz-plane, so p becomes e^{kθ}', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        expectAligns(d.pFrame.rotation, d.m, d.n);
        const inFrame = turnQuat(d.pFrame.rotation, d.p);
        expect(inFrame).toEqualQuat(fromPolar(Z_AXIS, input.theta), 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('the frames stay still while φ and θ play, even through q = ±1 and p = ±1', () => {
    fc.assert(
      fc.property(params, angle, angle, (input, phi, theta) => {
        const d = derive(input);
        const moved = derive({ ...input, phi, theta });
        expect(moved.qFrame.rotation).toEqualQuat(d.qFrame.rotation, 0);
        expect(moved.pFrame.rotation).toEqualQuat(d.pFrame.rotation, 0);
      }),
      PROPERTY_RUNS,
    );
    const atOne = derive({ n: vec3(1, 2, 3), phi: 0, m: vec3(-1, 0, 2), theta: Math.PI });
    expectAligns(atOne.qFrame.rotation, atOne.n, atOne.m);
    expect(atOne.qFrame.qAxisUndefined).toBe(false);
  });

  it('marks m along n as pOnAxis in q’s frame', () => {
    const d = derive({ n: vec3(0, 1, 1), phi: 0.5, m: vec3(0, -2, -2), theta: 0.2 });
    expect(d.qFrame.pOnAxis).toBe(true);
    expect(d.pFrame.pOnAxis).toBe(true);
    expectAligns(d.qFrame.rotation, d.n, d.m);
  });
});

describe('derive(params): errors', () => {
  it('throws a RangeError naming the axis when an axis is zero', () => {
    expect(() => derive({ n: ZERO3, phi: 0, m: X_AXIS, theta: 0 })).toThrow(RangeError);
    expect(() => derive({ n: ZERO3, phi: 0, m: X_AXIS, theta: 0 })).toThrow('axis of q');
    expect(() => derive({ n: X_AXIS, phi: 0, m: ZERO3, theta: 0 })).toThrow('axis of p');
  });
});
