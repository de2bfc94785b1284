/**
 * The matrices chapter in the reader's conventions: the 4×4 form with rows and columns w-last,
 * checked against the core's product read out w-last, and JPL's q ⊗ p as [p][q].
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  texNamedComponents,
  texRealAction,
  texRealForm,
} from '../../src/chapters/matrices/formulas';
import { inOrder } from '../../src/chapters/matrices/model';
import {
  type Components,
  type Matrix4,
  mul,
  mulMatrix4,
  product,
  toComponents,
  toReal4,
} from '../../src/quaternion';
import { anyQuat, PROPERTY_RUNS, PROPERTY_TIMEOUT_MS } from '../arbitraries';

/** m times a column of four numbers. */
function apply(m: Matrix4, v: Components): number[] {
  return m.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2] + row[3] * v[3]);
}

/** The largest difference of two lists of numbers, relative to their size. */
function miss(a: readonly number[], b: readonly number[]): number {
  const scale = Math.max(1, ...b.map(Math.abs));
  return Math.max(...a.map((x, i) => Math.abs(x - (b[i] ?? Number.NaN)))) / scale;
}

describe('the 4×4 form in the order (x, y, z, w)', () => {
  it(
    'takes p’s components w-last to qp’s, w-last',
    () => {
      fc.assert(
        fc.property(anyQuat, anyQuat, (q, p) => {
          const shown = apply(inOrder(toReal4(q), 'xyzw'), toComponents(p, 'xyzw'));
          expect(miss(shown, toComponents(mul(q, p), 'xyzw'))).toBeLessThan(1e-13);
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'multiplies as the quaternions do: [q][p] w-last is [qp] w-last',
    () => {
      fc.assert(
        fc.property(anyQuat, anyQuat, (q, p) => {
          const product4 = mulMatrix4(inOrder(toReal4(q), 'xyzw'), inOrder(toReal4(p), 'xyzw'));
          expect(miss(product4.flat(), inOrder(toReal4(mul(q, p)), 'xyzw').flat())).toBeLessThan(
            1e-13,
          );
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it('has q itself as its last column, and leaves w-first alone', () => {
    const q = { w: 0.1, x: 0.2, y: -0.3, z: 0.4 };
    const m = inOrder(toReal4(q), 'xyzw');
    expect(m.map((row) => row[3])).toEqual([0.2, -0.3, 0.4, 0.1]);
    expect(m[3]).toEqual([-0.2, 0.3, -0.4, 0.1]);
    expect(inOrder(toReal4(q), 'wxyz')).toEqual(toReal4(q));
  });
});

describe('JPL’s product as matrices', () => {
  it(
    'is q ⊗ p = [p][q] and p ⊗ q = [q][p], the matrices of q and p changing places',
    () => {
      fc.assert(
        fc.property(anyQuat, anyQuat, (q, p) => {
          const qp = mulMatrix4(toReal4(q), toReal4(p));
          const pq = mulMatrix4(toReal4(p), toReal4(q));
          // The first column of a product's 4×4 form is the product itself (it maps 1 to it).
          const firstColumn = (m: Matrix4) => m.map((row) => row[0]);
          expect(miss(firstColumn(pq), toComponents(product(q, p, 'jpl'), 'wxyz'))).toBeLessThan(
            1e-13,
          );
          expect(miss(firstColumn(qp), toComponents(product(p, q, 'jpl'), 'wxyz'))).toBeLessThan(
            1e-13,
          );
        }),
        PROPERTY_RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});

describe('the 4×4 form in letters', () => {
  it('is the article’s (6.6) w-first', () => {
    expect(texRealForm('wxyz')).toBe(
      String.raw`\begin{pmatrix} q_0 & -q_1 & -q_2 & -q_3 \\ q_1 & q_0 & -q_3 & q_2 \\ q_2 & q_3 & q_0 & -q_1 \\ q_3 & -q_2 & q_1 & q_0 \end{pmatrix}`,
    );
  });

  it('is laid out w-last with named components for xyzw (worked out by hand)', () => {
    expect(texRealForm('xyzw')).toBe(
      String.raw`\begin{pmatrix} q_w & -q_z & q_y & q_x \\ q_z & q_w & -q_x & q_y \\ -q_y & q_x & q_w & q_z \\ -q_x & -q_y & -q_z & q_w \end{pmatrix}`,
    );
  });

  it('labels the columns it acts on in the reader’s order', () => {
    expect(texRealAction('xyzw', 'p \\otimes q')).toBe(
      String.raw`\begin{pmatrix} (p \otimes q)_x \\ (p \otimes q)_y \\ (p \otimes q)_z \\ (p \otimes q)_w \end{pmatrix} = q\,\begin{pmatrix} p_x \\ p_y \\ p_z \\ p_w \end{pmatrix}`,
    );
  });

  it('names q₀…q₃ by letter w-last, and leaves them w-first', () => {
    expect(texNamedComponents('a = q_0 + i q_2,\\ b = q_1 + i q_3', 'xyzw')).toBe(
      'a = q_w + i q_y,\\ b = q_x + i q_z',
    );
    expect(texNamedComponents('q_0 + q_3', 'wxyz')).toBe('q_0 + q_3');
  });
});
