/**
 * The three.js and gl-matrix snippets are run here against the real libraries, on random
 * states, and must give the core's answer to 1e−12. The other libraries' snippets are checked
 * by their mapping in codeSnippetsMapping.test.ts.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  codeSnippet,
  dotQuat,
  formatNumber,
  fromAxisAngle,
  product,
  quat,
  rotateVector,
  slerpShort,
  vec3,
} from '../../src/quaternion';
import { nonZeroVec3, PROPERTY_TIMEOUT_MS, unitQuat } from '../arbitraries';
import { asQuat, asVec3, runSnippet as run } from './runSnippet';

/** A few hundred runs per operation and library: each builds and runs a function. */
const RUNS = { numRuns: 300 } as const;

const library = fc.constantFrom('three' as const, 'gl-matrix' as const);
const turn = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });
/** Pairs away from q = ±p, where the libraries switch to their own near-equal shortcuts. */
const slerpPair = fc.tuple(unitQuat, unitQuat).filter(([a, b]) => Math.abs(dotQuat(a, b)) < 0.999);

describe('three.js and gl-matrix snippets, run against the libraries', () => {
  it(
    'qp (Hamilton) and q ⊗ p (JPL) give the core product',
    () => {
      fc.assert(
        fc.property(library, unitQuat, unitQuat, fc.boolean(), (lib, q, p, jpl) => {
          const convention = jpl ? 'jpl' : 'hamilton';
          const got = asQuat(run(lib, { kind: 'product', q, p, convention }));
          expect(got).toEqualQuat(product(q, p, convention), 1e-12);
        }),
        RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'a vector turned actively (q v q⁻¹) and passively (q⁻¹ v q) matches the core',
    () => {
      fc.assert(
        fc.property(library, unitQuat, nonZeroVec3, fc.boolean(), (lib, q, v, passive) => {
          const sense = passive ? 'passive' : 'active';
          const got = asVec3(run(lib, { kind: 'rotate', q, v, sense }));
          expect(got).toBeVec3CloseTo(rotateVector(q, v, sense), 1e-12);
        }),
        RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'a quaternion from axis and angle equals fromAxisAngle, sign included',
    () => {
      fc.assert(
        fc.property(library, nonZeroVec3, turn, (lib, axis, angle) => {
          const got = asQuat(run(lib, { kind: 'axisAngle', axis, angle }));
          expect(got).toEqualQuat(fromAxisAngle(axis, angle), 1e-12);
        }),
        RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'slerp goes the short way, as slerpShort does',
    () => {
      const t01 = fc.double({ min: 0, max: 1, noNaN: true });
      fc.assert(
        fc.property(library, slerpPair, t01, (lib, [q, p], t) => {
          const got = asQuat(run(lib, { kind: 'slerp', q, p, t }));
          expect(got).toEqualQuat(slerpShort(q, p, t), 1e-12);
        }),
        RUNS,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});

describe('numbers in code', () => {
  it('are written so that they read back as exactly the same double', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        expect(Number(formatNumber(x))).toBe(x === 0 ? 0 : x);
        const digits = formatNumber(x)
          .replace(/^-|e.*$|\./g, '')
          .replace(/^0+|0+$/g, '');
        expect(digits.length).toBeLessThanOrEqual(17);
      }),
      { numRuns: 10_000 },
    );
  });

  it('NaN, ∞ and a zero axis are refused with a message, not written', () => {
    expect(() => formatNumber(Number.NaN)).toThrow(/not finite/);
    const q = quat(1, 0, 0, 0);
    expect(() => codeSnippet('three', { kind: 'product', q, p: quat(Infinity, 0, 0, 0) })).toThrow(
      RangeError,
    );
    expect(() =>
      codeSnippet('eigen', { kind: 'axisAngle', axis: vec3(0, 0, 0), angle: 1 }),
    ).toThrow(RangeError);
  });
});
