import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  BASIS_UNITS,
  basisQuat,
  fromAxisAngle,
  fromVector,
  mul,
  quat,
  ROTATED_BASIS,
  rotate,
  rotationFromBasis,
  sameRotation,
  unitProduct,
  vec3,
  X_AXIS,
  Y_AXIS,
  Z_AXIS,
} from '../../src/quaternion';
import { PROPERTY_RUNS, unitQuat } from '../arbitraries';

/** Hamilton's rules written out by hand: the row times the column (4.1, 4.1.1). */
const HAMILTON: Record<string, string> = {
  '11': '1',
  '1i': 'i',
  '1j': 'j',
  '1k': 'k',
  i1: 'i',
  ii: '-1',
  ij: 'k',
  ik: '-j',
  j1: 'j',
  ji: '-k',
  jj: '-1',
  jk: 'i',
  k1: 'k',
  ki: 'j',
  kj: '-i',
  kk: '-1',
};

describe('the unit table', () => {
  it('lists 1, i, j, k w-first, as quaternions', () => {
    expect(BASIS_UNITS).toEqual(['1', 'i', 'j', 'k']);
    expect(basisQuat('1')).toEqual(quat(1, 0, 0, 0));
    expect(basisQuat('j')).toEqual(quat(0, 0, 1, 0));
  });

  it('gives every product with Hamilton’s sign: ij = k, ji = −k, i² = −1 …', () => {
    for (const a of BASIS_UNITS) {
      for (const b of BASIS_UNITS) {
        const { sign, unit } = unitProduct(a, b);
        expect(`${sign < 0 ? '-' : ''}${unit}`, `${a}·${b}`).toBe(HAMILTON[`${a}${b}`]);
      }
    }
  });
});

describe('rotationFromBasis', () => {
  it('finds the identity for i, j, k, with the +z axis by convention', () => {
    const r = rotationFromBasis(X_AXIS, Y_AXIS, Z_AXIS);
    expect(r.angle).toBe(0);
    expect(r.axis).toEqual(Z_AXIS);
  });

  it('finds the rotation of any turned basis, half turns included', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const r = rotationFromBasis(rotate(q, X_AXIS), rotate(q, Y_AXIS), rotate(q, Z_AXIS));
        expect(sameRotation(r.rotation, q, 1e-9)).toBe(true);
        expect(r.angle).toBeGreaterThanOrEqual(0);
        expect(r.angle).toBeLessThanOrEqual(Math.PI + 1e-12);
      }),
      PROPERTY_RUNS,
    );
    const half = fromAxisAngle(vec3(1, 1, 0), Math.PI);
    const r = rotationFromBasis(rotate(half, X_AXIS), rotate(half, Y_AXIS), rotate(half, Z_AXIS));
    expect(r.angle).toBeCloseTo(Math.PI, 12);
  });

  it('the article’s i′, j′, k′ are i, j, k turned by about 70° about (−0.562, −0.757, −0.334)', () => {
    const { i, j, k } = ROTATED_BASIS;
    const r = rotationFromBasis(i, j, k);
    expect((r.angle * 180) / Math.PI).toBeCloseTo(70, 0);
    expect(r.axis).toBeVec3CloseTo(vec3(-0.562, -0.757, -0.334), 0.01);
    expect(rotate(r.rotation, X_AXIS)).toBeVec3CloseTo(i, 1e-4);
    expect(rotate(r.rotation, Z_AXIS)).toBeVec3CloseTo(k, 1e-4);
  });

  it('and multiply like i, j, k to about 1e−5: i′j′ = k′ (4.1.10)', () => {
    const { i, j, k } = ROTATED_BASIS;
    expect(mul(fromVector(i), fromVector(j))).toEqualQuat(fromVector(k), 1e-5);
  });
});
