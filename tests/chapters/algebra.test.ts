import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  ARTICLE_CHECK,
  BASIS_ROTATION,
  inverseCheck,
  termsOf,
  turnedBasis,
} from '../../src/chapters/algebra/model';
import { formatSignedUnit, formatUnitProduct, signRule } from '../../src/chapters/algebra/unitText';
import {
  BASIS_UNITS,
  conj,
  degToRad,
  derive,
  mul,
  scaleQuat,
  unitProduct,
  vec3,
} from '../../src/quaternion';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const MINUS = '\u2212';

describe('the table the chapter shows (4.1)', () => {
  it('reads i·j = k and j·i = −k', () => {
    expect(formatUnitProduct('i', 'j')).toBe('i · j = k');
    expect(formatUnitProduct('j', 'i')).toBe(`j · i = ${MINUS}k`);
    expect(formatUnitProduct('k', 'k')).toBe(`k · k = ${MINUS}1`);
  });

  it('explains each sign by the rule that gives it', () => {
    for (const a of BASIS_UNITS) {
      for (const b of BASIS_UNITS) {
        const rule = signRule(a, b);
        const { sign } = unitProduct(a, b);
        if (rule === 'algebra.rule.one' || rule === 'algebra.rule.cyclic') expect(sign).toBe(1);
        else expect(sign).toBe(-1);
      }
    }
    expect(signRule('k', 'i')).toBe('algebra.rule.cyclic');
    expect(signRule('i', 'k')).toBe('algebra.rule.anticyclic');
    expect(signRule('1', 'j')).toBe('algebra.rule.one');
    expect(signRule('j', 'j')).toBe('algebra.rule.square');
  });

  it('writes −1 and −k with a true minus', () => {
    expect(formatSignedUnit({ sign: -1, unit: '1' })).toBe(`${MINUS}1`);
    expect(formatSignedUnit({ sign: 1, unit: 'k' })).toBe('k');
  });
});

describe('the product formula drawn head to tail (5.2)', () => {
  it('has terms that sum to qp for every state', () => {
    const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
    fc.assert(
      fc.property(unitVec3, angle, unitVec3, angle, (n, phi, m, theta) => {
        const d = derive({ n, phi, m, theta });
        const t = termsOf(d);
        expect(t.sum).toEqualQuat(d.qp, 1e-14);
        expect(termsOf(d)).toBe(t);
      }),
      PROPERTY_RUNS,
    );
  });

  it('loses the vector product when the axes are parallel', () => {
    const axis = vec3(0.3, -0.4, 1);
    const t = termsOf(derive({ n: axis, phi: 0.7, m: axis, theta: 1.1 }));
    expect(Math.hypot(t.cross.x, t.cross.y, t.cross.z)).toBeLessThan(1e-15);
  });
});

describe('the rotated basis (4.1.7–4.1.10)', () => {
  it('multiplies like i, j, k to about 1e−5, as the article says', () => {
    expect(ARTICLE_CHECK.distance).toBeGreaterThan(0);
    expect(ARTICLE_CHECK.distance).toBeLessThan(1e-5);
  });

  it('is i, j, k turned by about 70°', () => {
    expect(BASIS_ROTATION.angle).toBeCloseTo(degToRad(70), 1);
  });

  it('keeps ij = k at every stage of the turn, and starts at i, j, k', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (turn) => {
        const b = turnedBasis(turn);
        expect(b.distance).toBeLessThan(1e-15);
        expect(mul(b.product, b.product)).toEqualQuat({ w: -1, x: 0, y: 0, z: 0 }, 1e-14);
      }),
      PROPERTY_RUNS,
    );
    expect(turnedBasis(0).i).toBeVec3CloseTo(vec3(1, 0, 0), 1e-15);
    expect(turnedBasis(1).k).toBeVec3CloseTo(vec3(-0.588012, 0.694097, 0.415274), 1e-4);
  });
});

describe('the inverse of a = s·q (5.3)–(5.6)', () => {
  const scale = fc.double({ noNaN: true, min: 0.25, max: 2 });

  it('has a ā = |a|² = s², a⁻¹ = ā / |a|², and a a⁻¹ = 1 to rounding', () => {
    fc.assert(
      fc.property(unitVec3, angle, scale, (n, phi, s) => {
        const q = derive({ n, phi, m: vec3(1, 2, 3), theta: 0 }).q;
        const c = inverseCheck(q, s);
        expect(c.a).toEqualQuat(scaleQuat(q, s), 0);
        expect(c.conjugate).toEqualQuat(conj(c.a), 0);
        expect(c.normSquared).toBeCloseTo(s * s, 12);
        expect(mul(c.a, c.conjugate).w).toBeCloseTo(c.normSquared, 12);
        expect(c.inverse).toEqualQuat(scaleQuat(c.conjugate, 1 / c.normSquared), 1e-12);
        expect(c.product).toEqualQuat({ w: 1, x: 0, y: 0, z: 0 }, 1e-12);
        expect(c.miss).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('measures the miss as the largest component of a a⁻¹ − 1', () => {
    const c = inverseCheck({ w: 0.6, x: 0, y: 0.8, z: 0 }, 2);
    const p = c.product;
    expect(c.miss).toBe(Math.max(Math.abs(p.w - 1), Math.abs(p.x), Math.abs(p.y), Math.abs(p.z)));
  });
});
