import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { texComplexMatrix, texRealMatrix } from '../../src/chapters/matrices/formulas';
import { matrixForms } from '../../src/chapters/matrices/model';
import { complex, derive, vec3 } from '../../src/quaternion';
import { PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

describe('the matrices chapter’s checks', () => {
  it('agree to rounding for every state: M(n, 2φ) = R(q), M vec p = vec(q p q⁻¹), and both products', () => {
    fc.assert(
      fc.property(unitVec3, angle, unitVec3, angle, (n, phi, m, theta) => {
        const f = matrixForms(derive({ n, phi, m, theta }), phi);
        expect(f.alpha).toBe(2 * phi);
        expect(f.rotationDifference).toBeLessThan(1e-12);
        expect(f.applyDifference).toBeLessThan(1e-12);
        expect(f.complexDifference).toBeLessThan(1e-12);
        expect(f.realDifference).toBeLessThan(1e-12);
        expect(f.detQ.re).toBeCloseTo(1, 12);
        expect(Math.abs(f.detQ.im)).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('at φ = 180° (q = −1) gives the identity rotation but minus the identity as 4×4', () => {
    const f = matrixForms(
      derive({ n: vec3(0, 0, 1), phi: Math.PI, m: vec3(1, 0, 0), theta: 0.3 }),
      Math.PI,
    );
    expect(f.fromQ[0][0]).toBeCloseTo(1, 15);
    expect(f.fromQ[1][1]).toBeCloseTo(1, 15);
    expect(f.realQ[0][0]).toBeCloseTo(-1, 15);
    expect(f.realQ[3][3]).toBeCloseTo(-1, 15);
  });

  it('caches one computation per derived state', () => {
    const d = derive({ n: vec3(1, 2, 3), phi: 0.4, m: vec3(0, 1, 0), theta: 1 });
    expect(matrixForms(d, 0.4)).toBe(matrixForms(d, 0.4));
  });
});

describe('the matrices’ formulas (formulas.ts)', () => {
  it('writes a coloured pmatrix with rows and columns in order', () => {
    expect(
      texRealMatrix(
        [
          [1, -0.5],
          [0, 2],
        ],
        '#0f0',
        1,
      ),
    ).toBe('\\textcolor{#0f0}{\\begin{pmatrix} 1.0 & -0.5 \\\\ 0.0 & 2.0 \\end{pmatrix}}');
    expect(texComplexMatrix([[complex(1, -2)]], '#00f', 1)).toBe(
      '\\textcolor{#00f}{\\begin{pmatrix} 1.0 - 2.0\\,i \\end{pmatrix}}',
    );
  });
});
