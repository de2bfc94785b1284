import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  applyMatrix3,
  axisAngleMatrix,
  conj,
  conjugationInFrame,
  derive,
  fromPolar,
  mul,
  neg,
  perpendicularTurn,
  quat,
  rotate,
  sandwichProduct,
  turnQuat,
  vec3,
  vectorPart,
  wrapAngle,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
  ZERO_PART,
} from '../../src/quaternion';
import { angle, anyQuat, nonZeroVec3, PROPERTY_RUNS, unitQuat, unitVec3 } from '../arbitraries';

describe('sandwichProduct(q, p) = q p q⁻¹ (6.24)', () => {
  it('keeps the scalar part and turns vec p by 2φ about n (6.27)', () => {
    fc.assert(
      fc.property(unitVec3, angle, unitQuat, (n, phi, p) => {
        const r = sandwichProduct(fromPolar(n, phi), p);
        expect(r.w).toBeCloseTo(p.w, 12);
        const turned = applyMatrix3(axisAngleMatrix(n, 2 * phi), vectorPart(p));
        expect(vectorPart(r)).toBeVec3CloseTo(turned, 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('gives the same answer for q and −q, although every product carries the sign', () => {
    fc.assert(
      fc.property(unitQuat, anyQuat, (q, p) => {
        expect(sandwichProduct(neg(q), p)).toEqualQuat(sandwichProduct(q, p), 1e-11);
      }),
      PROPERTY_RUNS,
    );
  });

  it('does not depend on the size of q, only on its direction', () => {
    const q = quat(2, -1, 0.5, 3);
    const p = quat(0.3, 1, -2, 0.5);
    expect(sandwichProduct(q, p)).toEqualQuat(sandwichProduct(scale4(q, 1e-3), p), 1e-12);
  });

  it('refuses the zero quaternion with a RangeError', () => {
    expect(() => sandwichProduct(quat(0, 0, 0, 0), quat(1, 0, 0, 0))).toThrow(RangeError);
  });
});

function scale4(q: ReturnType<typeof quat>, s: number) {
  return quat(q.w * s, q.x * s, q.y * s, q.z * s);
}

describe('perpendicularTurn(from, to, axis)', () => {
  it('measures a quarter turn about z as +90° and the reverse as −90°', () => {
    expect(perpendicularTurn(X_AXIS, Y_AXIS, Z_AXIS)).toBeCloseTo(Math.PI / 2, 15);
    expect(perpendicularTurn(Y_AXIS, X_AXIS, Z_AXIS)).toBeCloseTo(-Math.PI / 2, 15);
  });

  it('ignores the parts along the axis and the lengths', () => {
    expect(perpendicularTurn(vec3(2, 0, 5), vec3(0, 0.1, -3), Z_AXIS)).toBeCloseTo(Math.PI / 2, 14);
  });

  it('reports a half turn as +π, never −π', () => {
    expect(perpendicularTurn(X_AXIS, vec3(-1, -1e-17, 0), Z_AXIS)).toBe(Math.PI);
  });

  it('is undefined when either vector lies on the axis', () => {
    expect(perpendicularTurn(Z_AXIS, X_AXIS, Z_AXIS)).toBeUndefined();
    expect(perpendicularTurn(X_AXIS, vec3(0, 0, 0), Z_AXIS)).toBeUndefined();
  });

  it('finds the turn of a rotation about the axis, wrapped into (−π, π]', () => {
    fc.assert(
      fc.property(unitVec3, nonZeroVec3, angle, (n, v, a) => {
        const turn = perpendicularTurn(v, applyMatrix3(axisAngleMatrix(n, a), v), n);
        fc.pre(turn !== undefined && Math.abs(Math.abs(wrapAngle(a)) - Math.PI) > 1e-6);
        // The better conditioned the perpendicular part, the closer: allow for a short one.
        expect(turn).toBeCloseTo(wrapAngle(a), 5);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('conjugationInFrame: the article’s (6.25)–(6.29) in q’s special frame', () => {
  const params = fc.record({ n: nonZeroVec3, phi: angle, m: nonZeroVec3, theta: angle });

  it('gives the frame components of p q⁻¹ and q p q⁻¹ for every q and p', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const f = conjugationInFrame(d.qFrame.rotation, input.phi, d.p);
        expect(f.pqInv).toEqualQuat(turnQuat(d.qFrame.rotation, d.pqInv), 1e-12);
        expect(f.qpqInv).toEqualQuat(turnQuat(d.qFrame.rotation, d.qpqInv), 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('writes p as |p₀₃| e^{kθ₀₃} + j p₂ (6.29), with no i-part', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const f = conjugationInFrame(d.qFrame.rotation, input.phi, d.p);
        expect(Math.abs(f.p.x)).toBeLessThan(1e-12);
        if (f.theta03 === null) expect(f.p03).toBeLessThan(ZERO_PART);
        else {
          expect(f.p03 * Math.cos(f.theta03)).toBeCloseTo(d.p.w, 12);
          expect(f.p03 * Math.sin(f.theta03)).toBeCloseTo(f.p.z, 12);
        }
        expect(f.p2).toBe(f.p.y);
      }),
      PROPERTY_RUNS,
    );
  });

  it('turns the (w, z) part by −φ and then back, and the (x, y) part by φ and then 2φ', () => {
    // q along k (the frame is the identity): q = e^{k·30°}, p = 0.6 + 0.8 j.
    const phi = Math.PI / 6;
    const p = quat(0.6, 0, 0.8, 0);
    const f = conjugationInFrame(quat(1, 0, 0, 0), phi, p);
    const q = fromPolar(Z_AXIS, phi);
    expect(f.pqInv).toEqualQuat(mul(p, conj(q)), 1e-15);
    expect(f.qpqInv).toEqualQuat(mul(q, mul(p, conj(q))), 1e-15);
    expect(Math.atan2(f.pqInv.z, f.pqInv.w)).toBeCloseTo(-phi, 15);
    expect(Math.atan2(f.pqInv.y, f.pqInv.x) - Math.PI / 2).toBeCloseTo(phi, 15);
    expect(f.qpqInv.w).toBe(0.6);
    expect(vectorPart(f.qpqInv)).toBeVec3CloseTo(rotate(q, vec3(0, 0.8, 0)), 1e-15);
  });
});
