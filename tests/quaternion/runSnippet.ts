/**
 * Runs a generated three.js or gl-matrix snippet against the real library and reads its answer
 * back as the core's records. Used by the core's snippet tests and by the chapters' "Copy as
 * code" tests.
 */
import * as glMatrix from 'gl-matrix';
import * as THREE from 'three';
import { expect } from 'vitest';
import {
  codeSnippet,
  type Quat,
  quat,
  type SnippetOperation,
  type Vec3,
  vec3,
} from '../../src/quaternion';

// Doubles, so that gl-matrix can agree to 1e−12 (its default Float32Array keeps 7 digits;
// the snippet's comment says so).
glMatrix.glMatrix.setMatrixArrayType(Array);

const LIBRARIES: Record<string, unknown> = { three: THREE, 'gl-matrix': glMatrix };

/**
 * Runs a snippet as written, its `import { a, b } from 'lib';` lines turned into
 * `const { a, b } = libraries['lib'];`, and returns the value of its result variable.
 */
export function runSnippet(library: 'three' | 'gl-matrix', op: SnippetOperation): unknown {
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
export function asQuat(value: unknown): Quat {
  if (value instanceof THREE.Quaternion) return quat(value.w, value.x, value.y, value.z);
  const a = value as number[];
  return quat(a[3] ?? Number.NaN, a[0] ?? Number.NaN, a[1] ?? Number.NaN, a[2] ?? Number.NaN);
}

export function asVec3(value: unknown): Vec3 {
  if (value instanceof THREE.Vector3) return vec3(value.x, value.y, value.z);
  const a = value as number[];
  return vec3(a[0] ?? Number.NaN, a[1] ?? Number.NaN, a[2] ?? Number.NaN);
}
