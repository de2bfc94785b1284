import fc from 'fast-check';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { leftActionTerms, leftDegeneracy } from '../../src/chapters/reciprocity/leftAction';
import { NO_DIRECTION, sphericalTriangle, triangleOf } from '../../src/chapters/reciprocity/model';
import { leftActionTex, leftInvariantTex } from '../../src/chapters/reciprocity/reciprocityTex';
import { rightActionTerms } from '../../src/chapters/right/rightAction';
import { texNumber, texVec } from '../../src/components/tex';
import {
  add,
  angleBetween,
  degToRad,
  derive,
  distanceToAxis,
  scale,
  vec3,
  vectorPart,
  ZERO3,
} from '../../src/quaternion';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const state = fc.record({ n: unitVec3, phi: angle, m: unitVec3, theta: angle });
const DEFAULT = { n: vec3(-1, 1, 1), phi: degToRad(40), m: vec3(1, 2, 3), theta: degToRad(60) };

describe('one product, two readings (6.19) and (6.20)', () => {
  it('the left reading cos φ·vec p + sin φ·(n × vec p) + p₀ sin φ·n adds up to vec(qp)', () => {
    fc.assert(
      fc.property(state, (s) => {
        const t = leftActionTerms(derive(s));
        const sum = add(
          add(scale(t.vp, t.cosPhi), scale(t.nCrossVp, t.sinPhi)),
          scale(t.n, t.p0SinPhi),
        );
        expect(sum).toBeVec3CloseTo(t.vqp, 1e-12);
        expect(t.cosPhi).toBeCloseTo(Math.cos(s.phi), 12);
        expect(t.sinPhi).toBeCloseTo(Math.sin(s.phi), 12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('the left and the right readings build the same arrow from different terms', () => {
    fc.assert(
      fc.property(state, (s) => {
        const d = derive(s);
        const l = leftActionTerms(d);
        const r = rightActionTerms(d);
        const left = add(
          add(scale(l.vp, l.cosPhi), scale(l.nCrossVp, l.sinPhi)),
          scale(l.n, l.p0SinPhi),
        );
        const right = add(
          add(scale(r.vq, r.cosTheta), scale(r.vqCrossM, r.sinTheta)),
          scale(r.m, r.q0SinTheta),
        );
        expect(left).toBeVec3CloseTo(right, 1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('the product lies on both cylinders: its distances to n and m are the two radii', () => {
    fc.assert(
      fc.property(state, (s) => {
        const d = derive(s);
        const vqp = vectorPart(d.qp);
        expect(distanceToAxis(vqp, d.n)).toBeCloseTo(distanceToAxis(vectorPart(d.p), d.n), 12);
        expect(distanceToAxis(vqp, d.m)).toBeCloseTo(distanceToAxis(vectorPart(d.q), d.m), 12);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('leftDegeneracy: when the cylinder about n is only its axis line', () => {
  it('is none in general, pIsScalar for p = ±1 and pAlongN for parallel or antiparallel axes', () => {
    expect(leftDegeneracy(derive(DEFAULT))).toBe('none');
    expect(leftDegeneracy(derive({ ...DEFAULT, theta: 0 }))).toBe('pIsScalar');
    expect(leftDegeneracy(derive({ ...DEFAULT, theta: Math.PI }))).toBe('pIsScalar');
    expect(leftDegeneracy(derive({ ...DEFAULT, m: DEFAULT.n }))).toBe('pAlongN');
    expect(leftDegeneracy(derive({ ...DEFAULT, m: scale(DEFAULT.n, -3) }))).toBe('pAlongN');
    expect(leftDegeneracy(derive({ ...DEFAULT, phi: 0 }))).toBe('none');
  });
});

describe('the spherical triangle of vec q, vec p and vec(qp)', () => {
  it('has three proper arcs in general, each as long as the angle between its corners', () => {
    const d = derive(DEFAULT);
    const tri = sphericalTriangle(d);
    expect(tri.missing).toEqual([]);
    expect(tri.sides.map((s) => [s.from, s.to, s.kind])).toEqual([
      ['q', 'p', 'arc'],
      ['p', 'qp', 'arc'],
      ['qp', 'q', 'arc'],
    ]);
    expect(tri.sides[0].angle).toBeCloseTo(angleBetween(vectorPart(d.q), vectorPart(d.p)), 15);
    expect(tri.sides[1].angle).toBeCloseTo(angleBetween(vectorPart(d.p), vectorPart(d.qp)), 15);
  });

  it('leaves out both arcs to a corner with no direction: q = 1, q = −1, p = −1', () => {
    for (const [s, corner] of [
      [{ ...DEFAULT, phi: 0 }, 'q'],
      [{ ...DEFAULT, phi: Math.PI }, 'q'],
      [{ ...DEFAULT, theta: Math.PI }, 'p'],
    ] as const) {
      const tri = sphericalTriangle(derive(s));
      expect(tri.missing).toEqual([corner]);
      expect(tri.corners[corner]).toEqual(ZERO3);
      const touching = tri.sides.filter((side) => side.from === corner || side.to === corner);
      expect(touching.map((side) => side.kind)).toEqual(['missing', 'missing']);
      expect(touching.every((side) => side.angle === null)).toBe(true);
    }
  });

  it('leaves out the arcs to qp when the product is ±1 (p = q⁻¹)', () => {
    const tri = sphericalTriangle(derive({ ...DEFAULT, m: DEFAULT.n, theta: -DEFAULT.phi }));
    expect(tri.missing).toEqual(['qp']);
    expect(tri.sides[0].kind).toBe('opposite');
  });

  it('names a side between parallel directions a point, and between opposite ones a half circle', () => {
    // Parallel axes with both sines positive: every vector part lies along n, the same way.
    const same = sphericalTriangle(derive({ ...DEFAULT, m: DEFAULT.n }));
    expect(same.sides[0].kind).toBe('same');
    // Opposite axes: vec q and vec p point opposite ways.
    const opposite = sphericalTriangle(derive({ ...DEFAULT, m: scale(DEFAULT.n, -1) }));
    expect(opposite.sides[0].kind).toBe('opposite');
  });

  it('never reports a corner as present with a direction it does not have', () => {
    fc.assert(
      fc.property(state, (s) => {
        const tri = sphericalTriangle(derive(s));
        for (const c of ['q', 'p', 'qp'] as const) {
          const v = tri.corners[c];
          const len = Math.hypot(v.x, v.y, v.z);
          expect(len === 0 || len >= NO_DIRECTION).toBe(true);
          expect(tri.missing.includes(c)).toBe(len === 0);
        }
        for (const side of tri.sides) {
          if (side.angle !== null) expect(Number.isFinite(side.angle)).toBe(true);
        }
      }),
      PROPERTY_RUNS,
    );
  });

  it('is computed once per derived state and shared by the scene’s three arcs', () => {
    const d = derive(DEFAULT);
    expect(triangleOf(d)).toBe(triangleOf(d));
    const other = derive({ ...DEFAULT, phi: 0.1 });
    expect(triangleOf(other)).not.toBe(triangleOf(d));
  });
});

describe('the TeX of the left reading', () => {
  it('typesets in KaTeX and substitutes the current numbers', () => {
    for (const s of [DEFAULT, { ...DEFAULT, theta: 0 }, { ...DEFAULT, phi: -2 }]) {
      const d = derive(s);
      const t = leftActionTerms(d);
      for (const tex of [leftActionTex(t), leftInvariantTex(d)])
        expect(() =>
          katex.renderToString(tex, { displayMode: true, throwOnError: true }),
        ).not.toThrow();
      expect(leftActionTex(t)).toContain(texVec(t.vp));
      expect(leftActionTex(t)).toContain(texVec(vectorPart(d.qp)));
      expect(leftInvariantTex(d)).toContain(texNumber(d.leftCylinder.radius));
      expect(leftInvariantTex(d)).toContain(texNumber(d.qpDistanceToN));
    }
  });
});
