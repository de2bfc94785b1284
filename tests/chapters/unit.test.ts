import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { negationFormulas, unitFormulas } from '../../src/chapters/unit/formulas';
import { signText, unitView } from '../../src/chapters/unit/model';
import { texts as unitEn } from '../../src/chapters/unit/texts.en';
import { texts as unitRu } from '../../src/chapters/unit/texts.ru';
import { texQuat } from '../../src/components/tex';
import {
  applyMatrix3,
  axisAngleMatrix,
  degToRad,
  derive,
  type GeometryParams,
  neg,
  normalizeVec3,
  scale,
  vec3,
  vectorPart,
} from '../../src/quaternion';
import { angle, nonZeroVec3, PROPERTY_RUNS } from '../arbitraries';

const unitTexts = { en: unitEn, ru: unitRu };

const params: fc.Arbitrary<GeometryParams> = fc.record({
  n: nonZeroVec3,
  phi: angle,
  m: nonZeroVec3,
  theta: angle,
});

const STATE: GeometryParams = {
  n: vec3(-1, 1, 1),
  phi: degToRad(40),
  m: vec3(1, 2, 3),
  theta: degToRad(60),
};

describe('unitView: q and −q', () => {
  it('make the same rotation: q p q⁻¹ = (−q) p (−q)⁻¹, to rounding', () => {
    fc.assert(
      fc.property(params, (input) => {
        const v = unitView(derive(input));
        expect(v.negConj).toEqualQuat(v.conj, 1e-12);
        expect(v.conjDifference).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('give opposite products: (−q) p = −qp', () => {
    fc.assert(
      fc.property(params, (input) => {
        const v = unitView(derive(input));
        expect(v.negQp).toEqualQuat(neg(v.qp), 1e-15);
        expect(v.productSum).toBeLessThan(1e-15);
      }),
      PROPERTY_RUNS,
    );
  });

  it('turn vec p by 2φ about n, with the scalar part kept', () => {
    const d = derive(STATE);
    const v = unitView(d);
    const turned = applyMatrix3(
      axisAngleMatrix(normalizeVec3(STATE.n), degToRad(80)),
      vectorPart(d.p),
    );
    expect(vectorPart(v.conj)).toBeVec3CloseTo(turned, 1e-12);
    expect(v.conj.w).toBeCloseTo(d.p.w, 15);
  });

  it('put q and −q at opposite points of the ball, with opposite scalar parts', () => {
    const v = unitView(derive(STATE));
    expect(v.negBall.vector).toBeVec3CloseTo(scale(v.ball.vector, -1), 0);
    expect(v.ball.sign).toBe(1);
    expect(v.negBall.sign).toBe(-1);
    expect(v.ball.scalarSize).toBeCloseTo(Math.cos(degToRad(40)), 12);
    expect(v.alongN).toBeCloseTo(Math.sin(degToRad(40)), 15);
  });

  it('find no axis at q = ±1 and say it in the formula for n', () => {
    for (const phi of [0, Math.PI]) {
      const d = derive({ ...STATE, phi });
      const v = unitView(d);
      expect(v.ball.axis).toBeUndefined();
      const axisTex = unitFormulas(d, v, phi).find((f) => f.id === 'axis')?.tex ?? '';
      expect(axisTex).toContain('\\frac{(0,\\ 0,\\ 0)}{0}');
    }
  });

  it('is computed once per derived geometry', () => {
    const d = derive(STATE);
    expect(unitView(d)).toBe(unitView(d));
  });
});

describe('the live formulas (6.1), (6.31), (5.1)', () => {
  const d = derive(STATE);
  const v = unitView(d);
  const formulas = unitFormulas(d, v, STATE.phi);

  it('cite the article’s equations', () => {
    expect(formulas.map((f) => f.cite).filter(Boolean)).toEqual(['6.31', '6.1', '5.1']);
  });

  it('substitute q, its norm 1, its scalar part and its axis', () => {
    const byId = Object.fromEntries(formulas.map((f) => [f.id, f.tex]));
    expect(byId.polar).toContain(texQuat(d.q));
    expect(byId.polar).toContain('40.0^\\circ');
    expect(byId.norm).toContain('= 1.000');
    expect(byId.scalar).toContain('+0.7660');
    expect(byId.axis).toContain('(-0.577,\\ 0.577,\\ 0.577)');
  });

  it('show −q with the same rotation and the opposite product', () => {
    const byId = Object.fromEntries(negationFormulas(d, v).map((f) => [f.id, f.tex]));
    expect(byId.negQ).toContain(texQuat(d.negQ));
    expect(byId.negConj).toContain(texQuat(v.negConj));
    expect(byId.negQp).toContain(texQuat(d.negQp));
    expect(byId.negQp).toContain(texQuat(d.qp));
  });

  it('write the sign of q₀ with a true minus', () => {
    expect(signText(1)).toBe('+');
    expect(signText(-1)).toBe('\u2212');
    const dn = derive({ ...STATE, phi: degToRad(140) });
    const scalar = unitFormulas(dn, unitView(dn), degToRad(140)).find((f) => f.id === 'scalar');
    expect(scalar?.tex).toContain('-\\sqrt{1 - ');
  });
});

describe('the chapter’s texts', () => {
  it('use only the chapter’s own key prefixes', () => {
    for (const key of Object.keys(unitTexts.en))
      expect(key.startsWith('chapter.unit.') || key.startsWith('unit.'), key).toBe(true);
  });

  it('are written in Russian on the Russian side', () => {
    for (const key of ['unit.try', 'unit.notice', 'unit.why', 'unit.answer'] as const) {
      expect(unitTexts.ru[key]).toMatch(/[а-яё]/i);
      expect(unitTexts.ru[key]).not.toBe(unitTexts.en[key]);
    }
  });

  it('say that n is undefined at q = ±1, in both languages', () => {
    expect(unitTexts.en['unit.degenerate.noAxis']).toContain('undefined');
    expect(unitTexts.ru['unit.degenerate.noAxis']).toContain('не определена');
  });
});

describe('unitView: the other quaternion over the same point of the ball', () => {
  it('is −q̄ = −q₀ + vec q: the same vector part as q and the other sign of q₀', () => {
    fc.assert(
      fc.property(params, (s) => {
        const d = derive(s);
        const { otherSign } = unitView(d);
        expect(otherSign.w).toBeCloseTo(-d.q.w, 15);
        expect(otherSign.x).toBeCloseTo(d.q.x, 15);
        expect(otherSign.y).toBeCloseTo(d.q.y, 15);
        expect(otherSign.z).toBeCloseTo(d.q.z, 15);
      }),
      PROPERTY_RUNS,
    );
  });

  it('turns p by −2φ about n, the other way from q, while −q turns it by +2φ', () => {
    const d = derive(STATE);
    const n = normalizeVec3(STATE.n);
    const back = applyMatrix3(axisAngleMatrix(n, -2 * STATE.phi), vectorPart(d.p));
    const turned = vectorPart(unitView(d).otherSignConj);
    expect(turned.x).toBeCloseTo(back.x, 12);
    expect(turned.y).toBeCloseTo(back.y, 12);
    expect(turned.z).toBeCloseTo(back.z, 12);
    expect(unitView(d).otherSignConj.w).toBeCloseTo(d.p.w, 12);
  });

  it('is named and described apart from −q, in both languages', () => {
    for (const lang of ['en', 'ru'] as const) {
      const texts = unitTexts[lang];
      expect(texts['unit.figure.choice']).toContain('−q̄ = −q₀ + q₁i + q₂j + q₃k');
      expect(texts['unit.figure.negate']).toContain('−q = −q₀ − q₁i − q₂j − q₃k');
      expect(texts['unit.readout.otherSign']).not.toBe(texts['unit.readout.negQ']);
      expect(texts['unit.negate.halfTurn']).toContain('{result}');
    }
  });
});
