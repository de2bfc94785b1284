import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  addComplex,
  type Complex,
  type ComplexMatrix2,
  complex,
  conj,
  IDENTITY,
  type Matrix4,
  mul,
  mulComplex,
  mulComplexMatrix2,
  mulMatrix4,
  negComplex,
  norm,
  normSquared,
  type Quat,
  quat,
  quatFromReal4,
  toComplex2,
  toReal4,
} from '../../src/quaternion';
import { anyQuat, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS, unitQuat } from '../arbitraries';

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT_MS });

const PAIRS = [0, 1] as const;
const FOURS = [0, 1, 2, 3] as const;

const IDENTITY4: Matrix4 = [
  [1, 0, 0, 0],
  [0, 1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
];

function expectComplex2Close(actual: ComplexMatrix2, expected: ComplexMatrix2, tol: number) {
  for (const r of PAIRS) {
    for (const c of PAIRS) {
      const a = actual[r][c];
      const e = expected[r][c];
      expect(Math.abs(a.re - e.re), `re of entry (${r}, ${c})`).toBeLessThanOrEqual(tol);
      expect(Math.abs(a.im - e.im), `im of entry (${r}, ${c})`).toBeLessThanOrEqual(tol);
    }
  }
}

function expectMatrix4Close(actual: Matrix4, expected: Matrix4, tol: number) {
  for (const r of FOURS) {
    for (const c of FOURS) {
      expect(Math.abs(actual[r][c] - expected[r][c]), `entry (${r}, ${c})`).toBeLessThanOrEqual(
        tol,
      );
    }
  }
}

/** The determinant ad − bc of a 2×2 complex matrix. */
function determinant(m: ComplexMatrix2): Complex {
  return addComplex(mulComplex(m[0][0], m[1][1]), negComplex(mulComplex(m[0][1], m[1][0])));
}

/** M·(w, x, y, z)ᵀ, read back as a quaternion. */
function applyMatrix4(m: Matrix4, q: Quat): Quat {
  const v = [q.w, q.x, q.y, q.z] as const;
  const row = (r: 0 | 1 | 2 | 3) =>
    m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2] + m[r][3] * v[3];
  return quat(row(0), row(1), row(2), row(3));
}

const productTolerance = (a: Quat, b: Quat) => 1e-14 * norm(a) * norm(b) + 1e-15;

describe('toComplex2: the 2×2 complex form (6.4–6.5)', () => {
  it('writes 1 + 2i + 3j + 4k as [[1 + 3i, −2 + 4i], [2 + 4i, 1 − 3i]]', () => {
    expect(toComplex2(quat(1, 2, 3, 4))).toEqual([
      [complex(1, 3), complex(-2, 4)],
      [complex(2, 4), complex(1, -3)],
    ]);
  });

  it('is a homomorphism: toComplex2(a)·toComplex2(b) = toComplex2(ab)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        const product = mulComplexMatrix2(toComplex2(a), toComplex2(b));
        expectComplex2Close(product, toComplex2(mul(a, b)), productTolerance(a, b));
      }),
      PROPERTY_RUNS,
    );
  });

  it('has determinant |q|²', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const det = determinant(toComplex2(q));
        const tolerance = 1e-14 * normSquared(q);
        expect(Math.abs(det.re - normSquared(q))).toBeLessThanOrEqual(tolerance);
        expect(Math.abs(det.im)).toBeLessThanOrEqual(tolerance);
      }),
      PROPERTY_RUNS,
    );
  });

  it('has determinant 1 for a unit quaternion, as the article says after (6.4)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(Math.abs(determinant(toComplex2(q)).re - 1)).toBeLessThanOrEqual(1e-15);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('mulComplexMatrix2', () => {
  it('multiplies rows by columns', () => {
    const a: ComplexMatrix2 = [
      [complex(1, 1), complex(0, 0)],
      [complex(2, 0), complex(0, 1)],
    ];
    const b: ComplexMatrix2 = [
      [complex(0, 1), complex(1, 0)],
      [complex(3, 0), complex(0, -1)],
    ];
    expect(mulComplexMatrix2(a, b)).toEqual([
      [complex(-1, 1), complex(1, 1)],
      [complex(0, 5), complex(3, 0)],
    ]);
  });

  it('leaves a matrix alone when multiplied by the identity', () => {
    const m = toComplex2(quat(1, 2, 3, 4));
    expect(mulComplexMatrix2(toComplex2(IDENTITY), m)).toEqual(m);
    expect(mulComplexMatrix2(m, toComplex2(IDENTITY))).toEqual(m);
  });
});

describe('toReal4: the 4×4 real form (6.6)', () => {
  it('writes 1 + 2i + 3j + 4k as the article’s matrix', () => {
    expect(toReal4(quat(1, 2, 3, 4))).toEqual([
      [1, -2, -3, -4],
      [2, 1, -4, 3],
      [3, 4, 1, -2],
      [4, -3, 2, 1],
    ]);
  });

  it('is the matrix of left multiplication: toReal4(q)·p = qp', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (q, p) => {
        expect(applyMatrix4(toReal4(q), p)).toEqualQuat(mul(q, p), productTolerance(q, p));
      }),
      PROPERTY_RUNS,
    );
  });

  it('is a homomorphism: toReal4(a)·toReal4(b) = toReal4(ab)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        const product = mulMatrix4(toReal4(a), toReal4(b));
        expectMatrix4Close(product, toReal4(mul(a, b)), productTolerance(a, b));
      }),
      PROPERTY_RUNS,
    );
  });

  it('is orthogonal for a unit quaternion: toReal4(q)·toReal4(q̄) = I', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expectMatrix4Close(mulMatrix4(toReal4(q), toReal4(conj(q))), IDENTITY4, 1e-15);
      }),
      PROPERTY_RUNS,
    );
  });
});

describe('mulMatrix4 and quatFromReal4', () => {
  it('mulMatrix4 multiplies rows by columns', () => {
    const a: Matrix4 = [
      [1, 2, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 2, 0],
      [0, 0, 1, 1],
    ];
    const b: Matrix4 = [
      [0, 1, 0, 0],
      [1, 0, 0, 0],
      [0, 0, 1, 3],
      [0, 0, 0, 1],
    ];
    expect(mulMatrix4(a, b)).toEqual([
      [2, 1, 0, 0],
      [1, 0, 0, 0],
      [0, 0, 2, 6],
      [0, 0, 1, 4],
    ]);
    expect(mulMatrix4(IDENTITY4, a)).toEqual(a);
  });

  it('quatFromReal4 reads q back from the first column of toReal4(q)', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        expect(quatFromReal4(toReal4(q))).toEqualQuat(q, 0);
      }),
      PROPERTY_RUNS,
    );
    expect(quatFromReal4(IDENTITY4)).toEqual(IDENTITY);
  });
});
