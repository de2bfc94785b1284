/**
 * The three.js and gl-matrix snippets are run here against the real libraries, on random
 * states, and must give the core's answer to 1e−12. The other libraries' snippets are checked
 * by their mapping in codeSnippetsMapping.test.ts.
 */
import fc from 'fast-check';
import * as glMatrix from 'gl-matrix';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import {
  codeSnippet,
  dotQuat,
  formatNumber,
  fromAxisAngle,
  product,
  type Quat,
  quat,
  rotateVector,
  type SnippetOperation,
  slerpShort,
  type Vec3,
  vec3,
} from '../../src/quaternion';
import { nonZeroVec3, PROPERTY_TIMEOUT_MS, unitQuat } from '../arbitraries';

// Doubles, so that gl-matrix can agree to 1e−12 (its default Float32Array keeps 7 digits;
// the snippet's comment says so).
glMatrix.glMatrix.setMatrixArrayType(Array);

const LIBRARIES: Record<string, unknown> = { three: THREE, 'gl-matrix': glMatrix };
/** A few hundred runs per operation and library: each builds and runs a function. */
const RUNS = { numRuns: 300 } as const;

/**
 * Runs a snippet as written, its `import { a, b } from 'lib';` lines turned into
 * `const { a, b } = libraries['lib'];`, and returns the value of its result variable.
 */
function run(library: 'three' | 'gl-matrix', op: SnippetOperation): unknown {
  const snippet = codeSnippet(library, op);
  const body = snippet.code.replace(
    /^import \{([^}]*)\} from '([^']+)';$/gm,
    (_line, names: string, from: string) =>
      `const {${names}} = libraries[${JSON.stringify(from)}];`,
  );
  expect(body).not.toMatch(/^import /m);
  // The test's purpose: run the generated code itself, with the real libraries in scope.
  return new Function('libraries', `${body}\nreturn ${snippet.result};`)(LIBRARIES);
}

/** The library's answer as the core's record: three's {x, y, z, w} or gl-matrix's [x, y, z, w]. */
function asQuat(value: unknown): Quat {
  if (value instanceof THREE.Quaternion) return quat(value.w, value.x, value.y, value.z);
  const a = value as number[];
  return quat(a[3] ?? Number.NaN, a[0] ?? Number.NaN, a[1] ?? Number.NaN, a[2] ?? Number.NaN);
}
function asVec3(value: unknown): Vec3 {
  if (value instanceof THREE.Vector3) return vec3(value.x, value.y, value.z);
  const a = value as number[];
  return vec3(a[0] ?? Number.NaN, a[1] ?? Number.NaN, a[2] ?? Number.NaN);
}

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
