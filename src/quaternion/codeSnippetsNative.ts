/**
 * The snippets for Unity C#, Eigen, SciPy and GLSL (see codeSnippets.ts). None of these runs
 * in the browser; a test checks their mapping (component order, product order, constructor
 * order, units) against a table that cites each library's documentation.
 */

import { radToDeg } from './angles';
import type { Quat } from './quat';
import {
  type CodeSnippet,
  formatNumber,
  RESULT_NAME,
  type SnippetLibrary,
  type SnippetOperation,
  xyz,
  xyzw,
} from './snippetSyntax';
import type { Vec3 } from './vec3';

/** A C# float literal: the shortest double, with an f suffix (Unity works in 32-bit floats). */
function csFloat(x: number): string {
  return `${formatNumber(x)}f`;
}

/**
 * A literal that reads as floating point in C-like languages: GLSL has no implicit int → float
 * (`float t = 1;` is an error), and in C++ a double literal keeps Eigen's constructors unambiguous.
 */
function decimal(x: number): string {
  const s = formatNumber(x);
  return /[.e]/.test(s) ? s : `${s}.0`;
}

export function nativeSnippet(
  library: Exclude<SnippetLibrary, 'three' | 'gl-matrix'>,
  op: SnippetOperation,
): CodeSnippet {
  const result = RESULT_NAME[op.kind];
  if (library === 'unity') return { library, language: 'csharp', code: unity(op), result };
  if (library === 'eigen') return { library, language: 'cpp', code: eigen(op), result };
  if (library === 'scipy') return { library, language: 'python', code: scipy(op), result };
  return { library, language: 'glsl', code: glsl(op), result };
}

function unity(op: SnippetOperation): string {
  const cs = (q: Quat) => [q.x, q.y, q.z, q.w].map(csFloat).join(', ');
  const vec = (v: Vec3) => `new Vector3(${[v.x, v.y, v.z].map(csFloat).join(', ')})`;
  const lines = [
    '// Unity: new Quaternion(x, y, z, w) takes w LAST, floats are 32-bit, and the axes are left-handed (y up), so the same numbers look mirrored on screen.',
  ];
  if (op.kind === 'axisAngle') {
    lines.push(
      `Quaternion q = Quaternion.AngleAxis(${csFloat(radToDeg(op.angle))}, ${vec(op.axis)}); // AngleAxis takes DEGREES`,
    );
    return lines.join('\n');
  }
  lines.push(`Quaternion q = new Quaternion(${cs(op.q)});`);
  if (op.kind === 'rotate') {
    lines.push(
      op.sense === 'passive'
        ? `Vector3 rotated = Quaternion.Inverse(q) * ${vec(op.v)}; // q⁻¹ v q: the frame turns`
        : `Vector3 rotated = q * ${vec(op.v)}; // q v q⁻¹`,
    );
    return lines.join('\n');
  }
  lines.push(`Quaternion p = new Quaternion(${cs(op.p)});`);
  if (op.kind === 'product') {
    lines.push(
      op.convention === 'jpl'
        ? "Quaternion qp = p * q; // JPL's q ⊗ p is Hamilton's p q"
        : 'Quaternion qp = q * p; // q p: p acts first',
    );
  } else {
    lines.push(
      `Quaternion mid = Quaternion.Slerp(q, p, ${csFloat(op.t)}); // t is clamped to [0, 1]`,
    );
  }
  return lines.join('\n');
}

function eigen(op: SnippetOperation): string {
  const wxyz = (q: Quat) => [q.w, q.x, q.y, q.z].map(decimal).join(', ');
  const vec = (v: Vec3) => `Eigen::Vector3d(${[v.x, v.y, v.z].map(decimal).join(', ')})`;
  const lines = [
    '#include <Eigen/Geometry>',
    '// Eigen: Quaterniond(w, x, y, z) takes w FIRST, but coeffs() and the memory layout are (x, y, z, w).',
  ];
  if (op.kind === 'axisAngle') {
    lines.push(
      `Eigen::Quaterniond q(Eigen::AngleAxisd(${decimal(op.angle)}, ${vec(op.axis)})); // unit axis, radians`,
    );
    return lines.join('\n');
  }
  lines.push(`Eigen::Quaterniond q(${wxyz(op.q)});`);
  if (op.kind === 'rotate') {
    lines.push(
      op.sense === 'passive'
        ? `Eigen::Vector3d rotated = q.inverse() * ${vec(op.v)}; // q⁻¹ v q: the frame turns`
        : `Eigen::Vector3d rotated = q * ${vec(op.v)}; // q v q⁻¹`,
    );
    return lines.join('\n');
  }
  lines.push(`Eigen::Quaterniond p(${wxyz(op.p)});`);
  if (op.kind === 'product') {
    lines.push(
      op.convention === 'jpl'
        ? "Eigen::Quaterniond qp = p * q; // JPL's q ⊗ p is Hamilton's p q"
        : 'Eigen::Quaterniond qp = q * p; // q p: p acts first',
    );
  } else {
    lines.push(
      `Eigen::Quaterniond mid = q.slerp(${decimal(op.t)}, p); // slerp(t, other): t comes first`,
    );
  }
  return lines.join('\n');
}

function scipy(op: SnippetOperation): string {
  const lines = [
    op.kind === 'slerp'
      ? 'from scipy.spatial.transform import Rotation, Slerp'
      : 'from scipy.spatial.transform import Rotation',
    '# SciPy: from_quat and as_quat are [x, y, z, w], w LAST, unless scalar_first=True (SciPy >= 1.14), and r1 * r2 applies r2 FIRST.',
  ];
  if (op.kind === 'axisAngle') {
    lines.unshift('import numpy as np');
    lines.push(
      `q = Rotation.from_rotvec(${formatNumber(op.angle)} * np.array([${xyz(op.axis)}])).as_quat()  # rotation vector = angle (radians) times unit axis`,
    );
    return lines.join('\n');
  }
  lines.push(`q = Rotation.from_quat([${xyzw(op.q)}])`);
  if (op.kind === 'rotate') {
    lines.push(
      op.sense === 'passive'
        ? `rotated = q.inv().apply([${xyz(op.v)}])  # q⁻¹ v q: the frame turns`
        : `rotated = q.apply([${xyz(op.v)}])  # q v q⁻¹`,
    );
    return lines.join('\n');
  }
  lines.push(`p = Rotation.from_quat([${xyzw(op.p)}])`);
  if (op.kind === 'product') {
    lines.push(
      op.convention === 'jpl'
        ? "qp = (p * q).as_quat()  # JPL's q ⊗ p is Hamilton's p q"
        : 'qp = (q * p).as_quat()  # q p: p acts first',
    );
  } else {
    lines.push(
      `mid = Slerp([0, 1], Rotation.concatenate([q, p]))(${formatNumber(op.t)}).as_quat()  # the short way`,
    );
  }
  return lines.join('\n');
}

/** The helpers go at file scope; the lines after this one, inside a function such as main. */
const INSIDE_A_FUNCTION = '// In a function:';

const GLSL_MUL = [
  'vec4 quatMul(vec4 a, vec4 b) { // a b (Hamilton): b acts first',
  '  return vec4(a.w * b.xyz + b.w * a.xyz + cross(a.xyz, b.xyz), a.w * b.w - dot(a.xyz, b.xyz));',
  '}',
];
const GLSL_ROTATE = [
  'vec3 quatRotate(vec4 q, vec3 v) { // q v q⁻¹ for a unit q',
  '  vec3 t = 2.0 * cross(q.xyz, v);',
  '  return v + q.w * t + cross(q.xyz, t);',
  '}',
];
const GLSL_AXIS_ANGLE = [
  'vec4 quatAxisAngle(vec3 axis, float angle) { // rotation angle in radians',
  '  return vec4(normalize(axis) * sin(0.5 * angle), cos(0.5 * angle));',
  '}',
];
const GLSL_SLERP = [
  'vec4 quatSlerp(vec4 a, vec4 b, float t) { // the short way, as three.js and gl-matrix',
  '  float c = dot(a, b);',
  '  if (c < 0.0) { b = -b; c = -c; }',
  '  if (c > 0.9995) return normalize(mix(a, b, t));',
  '  float o = acos(c);',
  '  return (sin((1.0 - t) * o) * a + sin(t * o) * b) / sin(o);',
  '}',
];

function glsl(op: SnippetOperation): string {
  const vec4 = (q: Quat) => `vec4(${[q.x, q.y, q.z, q.w].map(decimal).join(', ')})`;
  const vec3 = (v: Vec3) => `vec3(${[v.x, v.y, v.z].map(decimal).join(', ')})`;
  const lines = [
    '// GLSL has no quaternion type: here a vec4 holds (x, y, z, w), w LAST, in 32-bit floats.',
  ];
  if (op.kind === 'axisAngle') {
    lines.push(...GLSL_AXIS_ANGLE, INSIDE_A_FUNCTION);
    lines.push(`vec4 q = quatAxisAngle(${vec3(op.axis)}, ${decimal(op.angle)});`);
    return lines.join('\n');
  }
  if (op.kind === 'rotate') {
    lines.push(...GLSL_ROTATE, INSIDE_A_FUNCTION, `const vec4 q = ${vec4(op.q)};`);
    lines.push(
      op.sense === 'passive'
        ? `vec3 rotated = quatRotate(vec4(-q.xyz, q.w), ${vec3(op.v)}); // q⁻¹ v q: the conjugate turns back`
        : `vec3 rotated = quatRotate(q, ${vec3(op.v)});`,
    );
    return lines.join('\n');
  }
  lines.push(...(op.kind === 'product' ? GLSL_MUL : GLSL_SLERP), INSIDE_A_FUNCTION);
  lines.push(`const vec4 q = ${vec4(op.q)};`, `const vec4 p = ${vec4(op.p)};`);
  if (op.kind === 'product') {
    lines.push(
      op.convention === 'jpl'
        ? "vec4 qp = quatMul(p, q); // JPL's q ⊗ p is Hamilton's p q"
        : 'vec4 qp = quatMul(q, p);',
    );
  } else {
    lines.push(`vec4 mid = quatSlerp(q, p, ${decimal(op.t)});`);
  }
  return lines.join('\n');
}
