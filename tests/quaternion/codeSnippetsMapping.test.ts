/**
 * The Unity, Eigen, SciPy and GLSL snippets cannot run here. Instead their numbers are read
 * back by patterns written from each library's documentation (the table below, with the
 * pages it relies on): which order the constructor takes, how a product, a rotation, an
 * axis-angle and a slerp are spelt, and in which units. A snippet passes when its numbers,
 * read that way, are the operation's own.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  type CodeSnippet,
  type ComponentOrder,
  codeSnippet,
  fromComponents,
  normalizeVec3,
  type Quat,
  SNIPPET_LIBRARIES,
  type SnippetLibrary,
  type Vec3,
  vec3,
} from '../../src/quaternion';
import { nonZeroVec3, unitQuat } from '../arbitraries';

interface Mapping {
  /** The documentation each row below is taken from. */
  readonly docs: readonly string[];
  /** A quaternion declared from four numbers: (name, numbers as written). */
  readonly declaration: RegExp;
  /** The order the constructor (or list) takes its four numbers in. */
  readonly order: ComponentOrder;
  /** How Hamilton's product a b is spelt. */
  readonly product: (a: string, b: string) => string;
  /** The active rotation q v q⁻¹ and the passive q⁻¹ v q, up to the vector's numbers. */
  readonly rotate: (q: string) => string;
  readonly rotatePassive: (q: string) => string;
  /** The quaternion from an axis and an angle: pattern with groups (angle, axis numbers). */
  readonly axisAngle: RegExp;
  readonly angleUnit: 'degrees' | 'radians';
  /** slerp from a (t = 0) to b (t = 1), T standing for t. */
  readonly slerp: (a: string, b: string) => string;
}

const TABLE: Record<Exclude<SnippetLibrary, 'three' | 'gl-matrix'>, Mapping> = {
  unity: {
    docs: [
      'https://docs.unity3d.com/ScriptReference/Quaternion-ctor.html', // Quaternion(x, y, z, w)
      'https://docs.unity3d.com/ScriptReference/Quaternion-operator_multiply.html', // lhs * rhs; rotation * point
      'https://docs.unity3d.com/ScriptReference/Quaternion.Inverse.html',
      'https://docs.unity3d.com/ScriptReference/Quaternion.AngleAxis.html', // angle in degrees
      'https://docs.unity3d.com/ScriptReference/Quaternion.Slerp.html', // Slerp(a, b, t)
    ],
    declaration: /Quaternion (\w+) = new Quaternion\(([^)]*)\);/g,
    order: 'xyzw',
    product: (a, b) => `${a} * ${b}`,
    rotate: (q) => `${q} * new Vector3(`,
    rotatePassive: (q) => `Quaternion.Inverse(${q}) * new Vector3(`,
    axisAngle: /Quaternion\.AngleAxis\(([^,]+), new Vector3\(([^)]*)\)\)/,
    angleUnit: 'degrees',
    slerp: (a, b) => `Quaternion.Slerp(${a}, ${b}, T)`,
  },
  eigen: {
    docs: [
      'https://eigen.tuxfamily.org/dox/classEigen_1_1Quaternion.html', // Quaternion(w, x, y, z); stored x, y, z, w
      'https://eigen.tuxfamily.org/dox/classEigen_1_1QuaternionBase.html', // operator*, inverse(), slerp(t, other)
      'https://eigen.tuxfamily.org/dox/classEigen_1_1AngleAxis.html', // AngleAxis(angle, axis), radians, unit axis
    ],
    declaration: /Eigen::Quaterniond (\w+)\(([^()]*)\);/g,
    order: 'wxyz',
    product: (a, b) => `${a} * ${b}`,
    rotate: (q) => `${q} * Eigen::Vector3d(`,
    rotatePassive: (q) => `${q}.inverse() * Eigen::Vector3d(`,
    axisAngle: /Eigen::AngleAxisd\(([^,]+), Eigen::Vector3d\(([^)]*)\)\)/,
    angleUnit: 'radians',
    slerp: (a, b) => `${a}.slerp(T, ${b})`,
  },
  scipy: {
    docs: [
      'https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Rotation.from_quat.html', // [x, y, z, w] unless scalar_first
      'https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Rotation.__mul__.html', // p * q: q first, then p
      'https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Rotation.apply.html',
      'https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Rotation.inv.html',
      'https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Rotation.from_rotvec.html', // angle × unit axis, radians
      'https://docs.scipy.org/doc/scipy/reference/generated/scipy.spatial.transform.Slerp.html',
    ],
    declaration: /(\w+) = Rotation\.from_quat\(\[([^\]]*)\]\)/g,
    order: 'xyzw',
    product: (a, b) => `(${a} * ${b}).as_quat()`,
    rotate: (q) => `${q}.apply([`,
    rotatePassive: (q) => `${q}.inv().apply([`,
    axisAngle: /Rotation\.from_rotvec\((\S+) \* np\.array\(\[([^\]]*)\]\)\)/,
    angleUnit: 'radians',
    slerp: (a, b) => `Slerp([0, 1], Rotation.concatenate([${a}, ${b}]))(T)`,
  },
  glsl: {
    docs: [
      // vec4(a, b, c, d) fills .x .y .z .w in that order (§5.4.2, §5.5); the layout is ours.
      'https://registry.khronos.org/OpenGL/specs/es/3.0/GLSL_ES_Specification_3.00.pdf',
    ],
    declaration: /const vec4 (\w+) = vec4\(([^)]*)\);/g,
    order: 'xyzw',
    product: (a, b) => `quatMul(${a}, ${b})`,
    rotate: (q) => `quatRotate(${q}, vec3(`,
    rotatePassive: (q) => `quatRotate(vec4(-${q}.xyz, ${q}.w), vec3(`,
    axisAngle: /quatAxisAngle\(vec3\(([^)]*)\), ([^)]+)\)/,
    angleUnit: 'radians',
    slerp: (a, b) => `quatSlerp(${a}, ${b}, T)`,
  },
};

const NATIVE = SNIPPET_LIBRARIES.filter(
  (l): l is keyof typeof TABLE => l !== 'three' && l !== 'gl-matrix',
);
const RUNS = { numRuns: 200 } as const;

/** A literal as written in the snippet (0.1f, 2.0, -3e-7) read back as a double. */
function literal(text: string): number {
  const value = Number(text.trim().replace(/f$/, ''));
  expect(Number.isNaN(value), `"${text}" is a number`).toBe(false);
  return value;
}
const numbers = (list: string) => list.split(',').map(literal);
const escapeRegExp = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** The quaternions a snippet declares, by name, read in the documented order. */
function declared(snippet: CodeSnippet, mapping: Mapping): Map<string, Quat> {
  const found = new Map<string, Quat>();
  for (const [, name, list] of snippet.code.matchAll(mapping.declaration)) {
    found.set(name ?? '', fromComponents(numbers(list ?? ''), mapping.order));
  }
  return found;
}
function nameOf(found: Map<string, Quat>, q: Quat): string {
  const hit = [...found].find(([, d]) => d.w === q.w && d.x === q.x && d.y === q.y && d.z === q.z);
  expect(hit, `a declaration of (${q.w}, ${q.x}, ${q.y}, ${q.z})`).toBeDefined();
  return hit?.[0] ?? '';
}
/** The three numbers written right after `prefix`. */
function vectorAfter(code: string, prefix: string): Vec3 {
  const match = new RegExp(`${escapeRegExp(prefix)}([^)\\]]*)`).exec(code);
  expect(match, prefix).not.toBeNull();
  const [x, y, z] = numbers(match?.[1] ?? '');
  return vec3(x ?? Number.NaN, y ?? Number.NaN, z ?? Number.NaN);
}

describe.each(NATIVE)('the %s snippet, read by its documentation', (library) => {
  const mapping = TABLE[library];

  it('cites its documentation, and its first comment names the pitfall of its order', () => {
    expect(mapping.docs.length).toBeGreaterThan(0);
    const snippet = codeSnippet(library, {
      kind: 'slerp',
      q: unitQuatOf(1),
      p: unitQuatOf(2),
      t: 0.5,
    });
    const comments = snippet.code.split('\n').filter((line) => /^(\/\/|#) /.test(line));
    expect(comments[0]).toMatch(mapping.order === 'wxyz' ? /w FIRST/ : /w LAST/);
  });

  it('declares q and p in the documented order and multiplies them in the documented order', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.boolean(), (q, p, jpl) => {
        const snippet = codeSnippet(library, {
          kind: 'product',
          q,
          p,
          convention: jpl ? 'jpl' : 'hamilton',
        });
        const found = declared(snippet, mapping);
        const [nq, np] = [nameOf(found, q), nameOf(found, p)];
        // JPL's q ⊗ p is Hamilton's p q.
        const expected = jpl ? mapping.product(np, nq) : mapping.product(nq, np);
        expect(snippet.code).toContain(`${snippet.result} = ${expected}`);
      }),
      RUNS,
    );
  });

  it('turns the vector by q (active) or by q⁻¹ (passive), with its numbers in x, y, z order', () => {
    fc.assert(
      fc.property(unitQuat, nonZeroVec3, fc.boolean(), (q, v, passive) => {
        const snippet = codeSnippet(library, {
          kind: 'rotate',
          q,
          v,
          sense: passive ? 'passive' : 'active',
        });
        const nq = nameOf(declared(snippet, mapping), q);
        const prefix = passive ? mapping.rotatePassive(nq) : mapping.rotate(nq);
        expect(snippet.code).toContain(`${snippet.result} = ${prefix}`);
        expect(vectorAfter(snippet.code, prefix)).toBeVec3CloseTo(v, 0);
      }),
      RUNS,
    );
  });

  it('builds the axis-angle quaternion from a unit axis and the angle in the documented unit', () => {
    const turn = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });
    fc.assert(
      fc.property(nonZeroVec3, turn, (axis, angle) => {
        const snippet = codeSnippet(library, { kind: 'axisAngle', axis, angle });
        const match = mapping.axisAngle.exec(snippet.code);
        expect(match).not.toBeNull();
        // GLSL's helper takes (axis, angle); the others (angle, axis).
        const [angleText, axisText] =
          library === 'glsl' ? [match?.[2], match?.[1]] : [match?.[1], match?.[2]];
        const written = literal(angleText ?? '');
        const radians = mapping.angleUnit === 'degrees' ? (written / 180) * Math.PI : written;
        expect(Math.abs(radians - angle)).toBeLessThanOrEqual(1e-15 * Math.max(1, Math.abs(angle)));
        const [x, y, z] = numbers(axisText ?? '');
        expect(vec3(x ?? 0, y ?? 0, z ?? 0)).toBeVec3CloseTo(normalizeVec3(axis), 1e-15);
      }),
      RUNS,
    );
  });

  it('slerps from q to p with t where the documentation puts it', () => {
    const t01 = fc.double({ min: 0, max: 1, noNaN: true });
    fc.assert(
      fc.property(unitQuat, unitQuat, t01, (q, p, t) => {
        const snippet = codeSnippet(library, { kind: 'slerp', q, p, t });
        const found = declared(snippet, mapping);
        const call = mapping.slerp(nameOf(found, q), nameOf(found, p));
        const pattern = escapeRegExp(call).replace('T', '([^,)]+)');
        const match = new RegExp(`${snippet.result} = ${pattern}`).exec(snippet.code);
        expect(match, call).not.toBeNull();
        expect(literal(match?.[1] ?? '')).toBe(t);
      }),
      RUNS,
    );
  });
});

function unitQuatOf(seed: number): Quat {
  const c = [Math.cos(seed), Math.sin(seed), 0.5, -0.25];
  const n = Math.hypot(...c);
  return fromComponents(
    c.map((x) => x / n),
    'wxyz',
  );
}
