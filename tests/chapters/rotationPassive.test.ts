/**
 * The rotation chapter in the passive sense (sense=passive): q⁻¹ p q, p's coordinates in the
 * frame that q turns, and that frame's axes x′, y′, z′ = R(q) e_x, R(q) e_y, R(q) e_z. Every
 * expectation comes from the core (sandwich, mul, inv, the preamble's matrix) or from the
 * article's formulas written out here, not from the chapter's code.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { passiveWorldFormulas } from '../../src/chapters/rotation/formulas';
import {
  coordinatesIn,
  leadProduct,
  leadRow,
  rotationView,
  stepIn,
  turnedAxes,
} from '../../src/chapters/rotation/model';
import { productName } from '../../src/chapters/rotation/names';
import { sandwichPlanes, twoStepPlanes } from '../../src/chapters/rotation/steps';
import { texts as rotationEn } from '../../src/chapters/rotation/texts.en';
import { texts as rotationRu } from '../../src/chapters/rotation/texts.ru';
import { rotationOperation } from '../../src/components/snippetOperations';
import {
  applyMatrix3,
  axisAngleMatrix,
  degToRad,
  derive,
  type GeometryParams,
  inv,
  type Matrix3,
  mul,
  normalizeVec3,
  sandwich,
  toMatrix3,
  turnQuat,
  type Vec3,
  vec3,
  vectorPart,
  wrapAngle,
} from '../../src/quaternion';
import { nonZeroVec3, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';
import { asVec3, runSnippet } from '../quaternion/runSnippet';

/** Angles in (−π, π] as the store holds them, spread over the range (not crowded near 0). */
const storedAngle = fc.integer({ min: -179_999, max: 180_000 }).map((k) => degToRad(k / 1000));

const params: fc.Arbitrary<GeometryParams> = fc.record({
  n: nonZeroVec3,
  phi: storedAngle,
  m: nonZeroVec3,
  theta: storedAngle,
});

/** Column `k` of a 3×3 matrix: where the matrix takes the k-th world axis. */
function column(m: Matrix3, k: 0 | 1 | 2): Vec3 {
  return vec3(m[0][k], m[1][k], m[2][k]);
}

/** The chapter's default state: φ = 40°, θ = 65°, generic axes. */
const GENERIC: GeometryParams = {
  n: vec3(0.23, -0.322, 0.919),
  phi: degToRad(40),
  m: vec3(0.869, 0.304, 0.391),
  theta: degToRad(65),
};

describe('the rotation chapter in the passive sense', () => {
  it('leads with q⁻¹ p q (passive) and q p q⁻¹ (active), as the core’s sandwich gives them', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const passive = leadProduct(d, 'passive');
        expect(passive).toBeQuatCloseTo(sandwich(d.q, d.p, 'passive'), 1e-12);
        expect(passive).toBeQuatCloseTo(mul(mul(inv(d.q), d.p), d.q), 1e-12);
        expect(leadProduct(d, 'active')).toBeQuatCloseTo(sandwich(d.q, d.p, 'active'), 1e-12);
      }),
      PROPERTY_RUNS,
    );
    expect(leadRow('passive')).toBe('qInvPq');
    expect(leadRow('active')).toBe('qpqInv');
  });

  it('turns the axes by R(q): the columns of q’s matrix and of M(n, 2φ)', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const axes = turnedAxes(d);
        const fromQ = toMatrix3(d.q);
        // The preamble's matrix of the turn by 2φ about the unit axis n, entry by entry.
        const fromAxis = axisAngleMatrix(normalizeVec3(input.n, 'n'), 2 * input.phi);
        const turned = [axes.x, axes.y, axes.z] as const;
        ([0, 1, 2] as const).forEach((k) => {
          expect(turned[k]).toBeVec3CloseTo(column(fromQ, k), 1e-12);
          expect(turned[k]).toBeVec3CloseTo(column(fromAxis, k), 1e-12);
        });
      }),
      PROPERTY_RUNS,
    );
  });

  it('q⁻¹ p q lists p’s components along x′, y′, z′: vec p turned by −2φ', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const shown = vectorPart(leadProduct(d, 'passive'));
        const vp = vectorPart(d.p);
        const along = (a: Vec3) => vp.x * a.x + vp.y * a.y + vp.z * a.z;
        const m = toMatrix3(d.q);
        expect(shown).toBeVec3CloseTo(
          vec3(along(column(m, 0)), along(column(m, 1)), along(column(m, 2))),
          1e-12,
        );
        const back = axisAngleMatrix(normalizeVec3(input.n, 'n'), -2 * input.phi);
        expect(shown).toBeVec3CloseTo(applyMatrix3(back, vp), 1e-12);
        expect(coordinatesIn(turnedAxes(d), vp)).toBeVec3CloseTo(shown, 1e-12);
        expect(leadProduct(d, 'passive').w).toBeCloseTo(d.p.w, 12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('takes no steps in the passive sense, whatever the link’s step', () => {
    for (const step of [0, 1, 2]) {
      expect(stepIn(step, 'passive')).toBe(0);
      expect(stepIn(step, 'active')).toBe(step);
    }
  });

  it('splits q⁻¹ p q on the 2+2 planes: (w, z) by −φ then +φ, (x, y) by −φ twice', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const planes = sandwichPlanes(d, 'passive');
        const frame = d.qFrame.rotation;
        const end = turnQuat(frame, mul(mul(inv(d.q), d.p), d.q));
        expect(planes.wz.end.value.re).toBeCloseTo(end.w, 12);
        expect(planes.wz.end.value.im).toBeCloseTo(end.z, 12);
        expect(planes.xy.end.value.re).toBeCloseTo(end.x, 12);
        expect(planes.xy.end.value.im).toBeCloseTo(end.y, 12);
        const phi = input.phi;
        // The angle of a short part is only as good as the products' rounding (about 1e-13
        // beside a long part on the other plane) over its length, which the turns keep.
        const same = (a: number | null, b: number, radius: number) => {
          if (a !== null)
            expect(Math.abs(wrapAngle(a - b))).toBeLessThan(Math.max(1e-9, 1e-13 / radius));
        };
        same(planes.wz.one, -phi, planes.wz.p.radius);
        same(planes.wz.two, phi, planes.wz.p.radius);
        same(planes.xy.one, -phi, planes.xy.p.radius);
        same(planes.xy.two, -phi, planes.xy.p.radius);
      }),
      {
        ...PROPERTY_RUNS,
        // Found by a run: p's (x, y) part 5e-5 long, its angle 1e-9 off beside a unit (w, z).
        examples: [
          [
            {
              n: { x: -1.15369446959297e-16, y: 0.001, z: 0 },
              phi: -0.5689075229800716,
              m: { x: 0, y: 0, z: 0.001 },
              theta: -0.00005235987755982989,
            },
          ],
        ],
      },
    );
    // At the generic state every part is there, so every turn is measured.
    const planes = sandwichPlanes(derive(GENERIC), 'passive');
    expect(planes.xy.one).toBeCloseTo(degToRad(-40), 12);
    expect(planes.xy.two).toBeCloseTo(degToRad(-40), 12);
    expect(planes.wz.one).toBeCloseTo(degToRad(-40), 12);
    expect(planes.wz.two).toBeCloseTo(degToRad(40), 12);
    // The active steps are unchanged: +φ twice in (x, y).
    expect(twoStepPlanes(derive(GENERIC)).xy.two).toBeCloseTo(degToRad(40), 12);
  });

  it('writes q⁻¹ p q in q’s frame as |p₀₃| e^{kθ₀₃} + j p₂ e^{k 2φ}', () => {
    fc.assert(
      fc.property(params, (input) => {
        const d = derive(input);
        const view = rotationView(d, input.phi);
        const pF = turnQuat(d.qFrame.rotation, d.p);
        const c = Math.cos(2 * input.phi);
        const s = Math.sin(2 * input.phi);
        // (i x + j y) e^{k 2φ} = i (x c + y s) + j (y c − x s); the (w, z) part stays.
        expect(view.framePassive).toBeQuatCloseTo(
          { w: pF.w, x: pF.x * c + pF.y * s, y: pF.y * c - pF.x * s, z: pF.z },
          1e-12,
        );
      }),
      PROPERTY_RUNS,
    );
    const tex = passiveWorldFormulas(derive(GENERIC), degToRad(40))
      .map((f) => f.tex)
      .join(' ');
    expect(tex).toContain('-2\\varphi = -80.0^\\circ');
  });

  it('names the products as JPL writes them', () => {
    expect(productName('qpqInv', true)).toBe('q⁻¹ ⊗ p ⊗ q');
    expect(productName('qInvPq', true)).toBe('q ⊗ p ⊗ q⁻¹');
    expect(productName('qInvPq', false)).toBe('q⁻¹ p q');
  });

  it(
    'copies as code what the passive readout shows, in three.js and gl-matrix',
    () => {
      fc.assert(
        fc.property(fc.constantFrom('three' as const, 'gl-matrix' as const), params, (lib, s) => {
          const d = derive(s);
          const op = rotationOperation(d, 'passive');
          expect(op).toMatchObject({ kind: 'rotate', sense: 'passive' });
          const rotated = asVec3(runSnippet(lib, op));
          expect(rotated).toBeVec3CloseTo(vectorPart(sandwich(d.q, d.p, 'passive')), 1e-9);
        }),
        { numRuns: 100 },
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('has the passive texts in both languages, with the same placeholders', () => {
    const keys = Object.keys(rotationEn).filter((k) => k.includes('passive'));
    expect(keys.length).toBeGreaterThan(10);
    const holes = (text: string) => [...text.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
    for (const key of keys) {
      const k = key as keyof typeof rotationEn;
      expect(rotationRu[k].length).toBeGreaterThan(0);
      expect(holes(rotationRu[k])).toEqual(holes(rotationEn[k]));
    }
    expect(rotationEn['rotation.passive.note']).toContain('−2φ');
    expect(rotationRu['rotation.passive.note']).toContain('−2φ');
  });
});
