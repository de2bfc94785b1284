import fc from 'fast-check';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it, vi } from 'vitest';
import {
  applyMatrix3,
  axisAngleMatrix,
  fromAxisAngle,
  fromPolar,
  fromVector,
  IDENTITY,
  inv,
  length,
  type Matrix3,
  mul,
  neg,
  perpendicularPart,
  type Quat,
  quat,
  rotate,
  rotationBetween,
  toMatrix3,
  vec3,
  vectorPart,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
} from '../../src/quaternion';
import {
  angle,
  anyQuat,
  nonZeroVec3,
  PROPERTY_RUNS,
  PROPERTY_TIMEOUT_MS,
  unitQuat,
  unitVec3,
} from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

const INDICES = [0, 1, 2] as const;

function expectMatrixClose(actual: Matrix3, expected: Matrix3, tolerance: number): void {
  for (const r of INDICES) {
    for (const c of INDICES) {
      expect(Math.abs(actual[r][c] - expected[r][c]), `entry (${r}, ${c})`).toBeLessThanOrEqual(
        tolerance,
      );
    }
  }
}

/** vec(q v q⁻¹) computed with full products: the definition that `rotate` shortcuts. */
const rotateByProducts = (q: Quat, v: { x: number; y: number; z: number }) =>
  vectorPart(mul(mul(q, fromVector(v)), inv(q)));

describe('rotate: vec(q v q⁻¹)', () => {
  it('a quarter turn about z maps x to y and y to −x', () => {
    const q = fromAxisAngle(Z_AXIS, Math.PI / 2);
    expect(rotate(q, X_AXIS)).toBeVec3CloseTo(Y_AXIS, 1e-15);
    expect(rotate(q, Y_AXIS)).toBeVec3CloseTo(vec3(-1, 0, 0), 1e-15);
    expect(rotate(q, Z_AXIS)).toBeVec3CloseTo(Z_AXIS, 1e-15);
  });

  it('the identity leaves every vector alone', () => {
    expect(rotate(IDENTITY, vec3(1, -2, 3))).toBeVec3CloseTo(vec3(1, -2, 3), 0);
  });

  it('equals vec(q · fromVector(v) · q⁻¹)', () => {
    fc.assert(
      fc.property(unitQuat, nonZeroVec3, (q, v) => {
        expect(rotate(q, v)).toBeVec3CloseTo(rotateByProducts(q, v), 1e-13 * length(v));
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps lengths', () => {
    fc.assert(
      fc.property(unitQuat, nonZeroVec3, (q, v) => {
        expect(Math.abs(length(rotate(q, v)) - length(v))).toBeLessThanOrEqual(1e-14 * length(v));
      }),
      PROPERTY_RUNS,
    );
  });

  it('q and −q rotate alike', () => {
    fc.assert(
      fc.property(unitQuat, nonZeroVec3, (q, v) => {
        expect(rotate(neg(q), v)).toBeVec3CloseTo(rotate(q, v), 1e-14 * length(v));
      }),
      PROPERTY_RUNS,
    );
  });

  it('rotating by ab is rotating by b first, then by a', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, nonZeroVec3, (a, b, v) => {
        expect(rotate(mul(a, b), v)).toBeVec3CloseTo(rotate(a, rotate(b, v)), 1e-13 * length(v));
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('toMatrix3 and applyMatrix3', () => {
  it('the matrix of a 90° turn about z maps x to y', () => {
    const m = toMatrix3(fromAxisAngle(Z_AXIS, Math.PI / 2));
    expect(applyMatrix3(m, X_AXIS)).toBeVec3CloseTo(Y_AXIS, 1e-15);
    expectMatrixClose(
      m,
      [
        [0, -1, 0],
        [1, 0, 0],
        [0, 0, 1],
      ],
      1e-15,
    );
  });

  it('applyMatrix3 multiplies rows by the vector', () => {
    const m: Matrix3 = [
      [1, 2, 3],
      [4, 5, 6],
      [7, 8, 10],
    ];
    expect(applyMatrix3(m, vec3(1, -1, 2))).toBeVec3CloseTo(vec3(5, 11, 19), 0);
  });

  it('toMatrix3(q)·v agrees with rotate(q, v), and −q gives the same matrix', () => {
    fc.assert(
      fc.property(unitQuat, nonZeroVec3, (q, v) => {
        expect(applyMatrix3(toMatrix3(q), v)).toBeVec3CloseTo(rotate(q, v), 1e-13 * length(v));
        expectMatrixClose(toMatrix3(neg(q)), toMatrix3(q), 0);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('axisAngleMatrix: the preamble’s M(n, α)', () => {
  it('equals toMatrix3(fromAxisAngle(n, α))', () => {
    fc.assert(
      fc.property(unitVec3, angle, (n, alpha) => {
        expectMatrixClose(axisAngleMatrix(n, alpha), toMatrix3(fromAxisAngle(n, alpha)), 1e-14);
      }),
      PROPERTY_RUNS,
    );
  });

  it('turns by the right-hand rule: 90° about x maps y to z', () => {
    expect(applyMatrix3(axisAngleMatrix(X_AXIS, Math.PI / 2), Y_AXIS)).toBeVec3CloseTo(
      Z_AXIS,
      1e-15,
    );
  });
});

describe('conjugation q p q⁻¹ (DESIGN geometry 4)', () => {
  it('keeps p₀ and turns vec p by 2φ about n', () => {
    fc.assert(
      fc.property(anyQuat, unitVec3, angle, (p, n, phi) => {
        const q = fromPolar(n, phi);
        const result = mul(mul(q, p), inv(q));
        const tolerance = 1e-13 * Math.hypot(p.w, p.x, p.y, p.z);
        expect(Math.abs(result.w - p.w)).toBeLessThanOrEqual(tolerance);
        const expected = applyMatrix3(axisAngleMatrix(n, 2 * phi), vectorPart(p));
        expect(vectorPart(result)).toBeVec3CloseTo(expected, tolerance);
      }),
      PROPERTY_RUNS,
    );
  });

  it('q⁻¹ p q turns the other way, by −2φ', () => {
    fc.assert(
      fc.property(anyQuat, unitVec3, angle, (p, n, phi) => {
        const q = fromPolar(n, phi);
        const result = mul(mul(inv(q), p), q);
        const tolerance = 1e-13 * Math.hypot(p.w, p.x, p.y, p.z);
        expect(Math.abs(result.w - p.w)).toBeLessThanOrEqual(tolerance);
        const expected = applyMatrix3(axisAngleMatrix(n, -2 * phi), vectorPart(p));
        expect(vectorPart(result)).toBeVec3CloseTo(expected, tolerance);
      }),
      PROPERTY_RUNS,
    );
  });

  it('goes in two steps: p q⁻¹ turns vec p⊥n by +φ, then q(p q⁻¹) by another +φ', () => {
    fc.assert(
      fc.property(unitQuat, unitVec3, angle, (p, n, phi) => {
        const q = fromPolar(n, phi);
        const halfway = mul(p, inv(q));
        const turnedOnce = applyMatrix3(
          axisAngleMatrix(n, phi),
          perpendicularPart(vectorPart(p), n),
        );
        expect(perpendicularPart(vectorPart(halfway), n)).toBeVec3CloseTo(turnedOnce, 1e-14);
        const turnedTwice = applyMatrix3(axisAngleMatrix(n, phi), turnedOnce);
        const done = mul(q, halfway);
        expect(perpendicularPart(vectorPart(done), n)).toBeVec3CloseTo(turnedTwice, 1e-14);
      }),
      PROPERTY_RUNS,
    );
  });

  it('φ = 45° about z turns the vector x by 90°, to y', () => {
    const q = fromPolar(Z_AXIS, Math.PI / 4);
    const result = mul(mul(q, quat(0, 1, 0, 0)), inv(q));
    expect(result).toEqualQuat(quat(0, 0, 1, 0), 1e-15);
  });
});

describe('rotationBetween: the shortest turn from one direction to another', () => {
  const unit = (v: { x: number; y: number; z: number }) => {
    const r = Math.hypot(v.x, v.y, v.z);
    return vec3(v.x / r, v.y / r, v.z / r);
  };

  it('takes â to b̂ with w ≥ 0, and equals three.js setFromUnitVectors', () => {
    fc.assert(
      fc.property(nonZeroVec3, nonZeroVec3, (a, b) => {
        const q = rotationBetween(a, b);
        expect(Math.hypot(q.w, q.x, q.y, q.z)).toBeCloseTo(1, 12);
        expect(q.w).toBeGreaterThanOrEqual(0);
        const turned = rotate(q, unit(a));
        const target = unit(b);
        expect(
          length(vec3(turned.x - target.x, turned.y - target.y, turned.z - target.z)),
        ).toBeLessThan(1e-9);
        const u = unit(a);
        const v = unit(b);
        fc.pre(1 + u.x * v.x + u.y * v.y + u.z * v.z > 1e-6);
        const three = new Quaternion().setFromUnitVectors(
          new Vector3(u.x, u.y, u.z),
          new Vector3(v.x, v.y, v.z),
        );
        expect(q).toEqualQuat(quat(three.w, three.x, three.y, three.z), 1e-9);
      }),
      PROPERTY_RUNS,
    );
  });

  it('turns about â × b̂, so a vector along the axis stays put', () => {
    const q = rotationBetween(X_AXIS, Y_AXIS);
    expect(q).toEqualQuat(fromPolar(Z_AXIS, Math.PI / 4), 1e-15);
    expect(rotationBetween(vec3(2, 0, 0), vec3(2, 0, 0))).toEqualQuat(IDENTITY, 0);
  });

  it('gives a half turn about an axis ⊥ â for opposite directions', () => {
    fc.assert(
      fc.property(unitVec3, (a) => {
        const q = rotationBetween(a, vec3(-a.x, -a.y, -a.z));
        expect(q.w).toBe(0);
        expect(Math.abs(q.x * a.x + q.y * a.y + q.z * a.z)).toBeLessThan(1e-12);
        const turned = rotate(q, a);
        expect(length(vec3(turned.x + a.x, turned.y + a.y, turned.z + a.z))).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });
});
