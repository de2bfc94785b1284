import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  axisAngleMatrix,
  complex,
  detComplex2,
  maxEntryDifference,
  mul,
  mulComplexMatrix2,
  mulMatrix4,
  normSquared,
  toAxisAngle,
  toComplex2,
  toMatrix3,
  toReal4,
} from '../../src/quaternion';
import { anyQuat, PROPERTY_RUNS, unitQuat } from '../arbitraries';

describe('maxEntryDifference', () => {
  it('is the largest entry-wise difference, real or complex', () => {
    expect(
      maxEntryDifference(
        [
          [1, 2],
          [3, 4],
        ],
        [
          [1, 2.5],
          [2, 4],
        ],
      ),
    ).toBe(1);
    expect(maxEntryDifference([[complex(0, 0)]], [[complex(3, 4)]])).toBe(5);
    expect(maxEntryDifference([[0]], [[0]])).toBe(0);
  });

  it('is NaN when an entry is NaN, and refuses matrices of different shapes', () => {
    expect(maxEntryDifference([[Number.NaN]], [[0]])).toBeNaN();
    expect(() => maxEntryDifference([[1, 2]], [[1]])).toThrow(RangeError);
    expect(() => maxEntryDifference([[1]], [[1], [2]])).toThrow(RangeError);
  });

  it('shows the preamble’s M(n, 2φ) equal to toMatrix3(q) for every unit q', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const { axis, angle } = toAxisAngle(q);
        expect(maxEntryDifference(axisAngleMatrix(axis, angle), toMatrix3(q))).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });

  it('shows both matrix forms multiplying like the quaternions (6.4–6.6)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (q, p) => {
        const scale = normSquared(q) + normSquared(p);
        const real = maxEntryDifference(mulMatrix4(toReal4(q), toReal4(p)), toReal4(mul(q, p)));
        const cplx = maxEntryDifference(
          mulComplexMatrix2(toComplex2(q), toComplex2(p)),
          toComplex2(mul(q, p)),
        );
        expect(real).toBeLessThan(1e-13 * scale);
        expect(cplx).toBeLessThan(1e-13 * scale);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('detComplex2', () => {
  it('is |q|², a real number, for the 2×2 form of any q', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const d = detComplex2(toComplex2(q));
        expect(d.re).toBeCloseTo(normSquared(q), 10);
        expect(Math.abs(d.im)).toBeLessThan(1e-12);
      }),
      PROPERTY_RUNS,
    );
  });
});
