import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { NO_DIRECTION, sphericalTriangle, triangleOf } from '../../src/chapters/reciprocity/model';
import {
  angleBetween,
  degToRad,
  derive,
  scale,
  vec3,
  vectorPart,
  ZERO3,
} from '../../src/quaternion';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const state = fc.record({ n: unitVec3, phi: angle, m: unitVec3, theta: angle });
const DEFAULT = { n: vec3(-1, 1, 1), phi: degToRad(40), m: vec3(1, 2, 3), theta: degToRad(60) };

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
