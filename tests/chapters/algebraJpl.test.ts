/**
 * The algebra chapter under JPL's product: the table, the rule for each sign, and the product
 * formula with the sign of its cross term changed, each against an independent computation
 * (Hamilton's mul with the factors swapped, or hand values).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { termsOf } from '../../src/chapters/algebra/model';
import { formatUnitProduct, signRule } from '../../src/chapters/algebra/unitText';
import {
  add,
  BASIS_UNITS,
  basisQuat,
  derive,
  fromScalarVector,
  mul,
  scaleQuat,
  sub,
  unitProductIn,
  vec3,
} from '../../src/quaternion';
import { angle, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitVec3 } from '../arbitraries';

const MINUS = '\u2212';

describe('JPL’s table of 1, i, j, k', () => {
  it('is Hamilton’s mul with the factors swapped, in all 16 cells', () => {
    for (const row of BASIS_UNITS) {
      for (const column of BASIS_UNITS) {
        const cell = unitProductIn(row, column, 'jpl');
        const expected = mul(basisQuat(column), basisQuat(row));
        expect(scaleQuat(basisQuat(cell.unit), cell.sign), `${row} ⊗ ${column}`).toEqualQuat(
          expected,
          0,
        );
      }
    }
  });

  it('reads i ⊗ j = −k, j ⊗ i = k and i ⊗ i = −1, as JPL’s texts write them', () => {
    expect(formatUnitProduct('i', 'j', 'jpl')).toBe(`i ⊗ j = ${MINUS}k`);
    expect(formatUnitProduct('j', 'i', 'jpl')).toBe('j ⊗ i = k');
    expect(formatUnitProduct('k', 'i', 'jpl')).toBe(`k ⊗ i = ${MINUS}j`);
    expect(formatUnitProduct('i', 'i', 'jpl')).toBe(`i ⊗ i = ${MINUS}1`);
    expect(formatUnitProduct('1', 'k', 'jpl')).toBe('1 ⊗ k = k');
    expect(formatUnitProduct('i', 'j')).toBe('i · j = k');
  });

  it('explains each sign by JPL’s rule: along the cycle minus, against it plus', () => {
    for (const a of BASIS_UNITS) {
      for (const b of BASIS_UNITS) {
        const rule = signRule(a, b, 'jpl');
        const hamilton = mul(basisQuat(b), basisQuat(a));
        const sign = Math.sign(hamilton.w + hamilton.x + hamilton.y + hamilton.z);
        if (rule === 'algebra.rule.one' || rule === 'algebra.rule.anticyclicJpl')
          expect(sign, `${a} ⊗ ${b}`).toBe(1);
        else expect(sign, `${a} ⊗ ${b}`).toBe(-1);
      }
    }
    expect(signRule('i', 'j', 'jpl')).toBe('algebra.rule.cyclicJpl');
    expect(signRule('k', 'j', 'jpl')).toBe('algebra.rule.anticyclicJpl');
    expect(signRule('j', 'j', 'jpl')).toBe('algebra.rule.square');
    expect(signRule('i', 'j')).toBe('algebra.rule.cyclic');
  });
});

describe('the product formula in JPL’s product (5.2)', () => {
  it(
    'has −[u, v] in u ⊗ v and +[u, v] in v ⊗ u, the numbers shown',
    () => {
      fc.assert(
        fc.property(unitVec3, angle, unitVec3, angle, (n, phi, m, theta) => {
          const d = derive({ n, phi, m, theta });
          const t = termsOf(d);
          const scalar = t.u0v0 + t.minusDot;
          const withoutCross = add(t.u0v, t.v0u);
          // JPL's u ⊗ v is Hamilton's v u.
          const uJplV = mul(d.p, d.q);
          expect(fromScalarVector(scalar, sub(withoutCross, t.cross))).toEqualQuat(uJplV, 1e-14);
          // JPL's v ⊗ u is Hamilton's u v, the readout's value.
          expect(fromScalarVector(scalar, add(withoutCross, t.cross))).toEqualQuat(
            mul(d.q, d.p),
            1e-14,
          );
          expect(t.sum).toEqualQuat(mul(d.q, d.p), 1e-14);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('is Hamilton’s when the axes are parallel, where [u, v] = 0', () => {
    const axis = vec3(0.3, -0.4, 1);
    const d = derive({ n: axis, phi: 0.4, m: axis, theta: 1.3 });
    expect(mul(d.p, d.q)).toEqualQuat(termsOf(d).sum, 1e-15);
  });
});
