/**
 * "Copy as code": the code that computes the current operation in another library, with the
 * current numbers (DESIGN.md, item 14). Every library here multiplies by Hamilton's rule and
 * rotates actively (q v q⁻¹); they differ in the order of the four numbers, in how a product
 * is spelt, and in units. Each snippet opens with one comment line on its library's pitfall.
 *
 * Numbers are written as JavaScript's `String(x)` writes them: the shortest decimal that reads
 * back as exactly the same double (17 significant digits at most), so that a snippet computes
 * with the very numbers on screen. Unity and GLSL then round them to 32-bit floats.
 */
import { nativeSnippet } from './codeSnippetsNative';
import {
  type CodeSnippet,
  formatNumber,
  RESULT_NAME,
  type SnippetLibrary,
  type SnippetOperation,
  xyz,
  xyzw,
} from './snippetSyntax';
import { normalizeVec3 } from './vec3';

/**
 * The snippet that computes `op` in `library`.
 * @throws RangeError for a non-finite number, or a zero axis.
 */
export function codeSnippet(library: SnippetLibrary, op: SnippetOperation): CodeSnippet {
  const checked = checkedOperation(op);
  if (library === 'three') return threeSnippet(checked);
  if (library === 'gl-matrix') return glMatrixSnippet(checked);
  return nativeSnippet(library, checked);
}

function checkedOperation(op: SnippetOperation): SnippetOperation {
  const numbers =
    op.kind === 'product' || op.kind === 'slerp'
      ? [op.q.w, op.q.x, op.q.y, op.q.z, op.p.w, op.p.x, op.p.y, op.p.z]
      : op.kind === 'rotate'
        ? [op.q.w, op.q.x, op.q.y, op.q.z, op.v.x, op.v.y, op.v.z]
        : [op.angle];
  numbers.forEach(formatNumber);
  if (op.kind === 'slerp') formatNumber(op.t);
  // Libraries want a unit axis; pass one, so that the snippet's numbers are what it uses.
  return op.kind === 'axisAngle' ? { ...op, axis: normalizeVec3(op.axis, 'axis') } : op;
}

function threeSnippet(op: SnippetOperation): CodeSnippet {
  const lines = [
    "import { Quaternion, Vector3 } from 'three';",
    '// three.js: new Quaternion(x, y, z, w) takes w LAST, and multiply/premultiply change the quaternion they are called on.',
  ];
  const result = RESULT_NAME[op.kind];
  if (op.kind === 'axisAngle') {
    lines.push(
      `const q = new Quaternion().setFromAxisAngle(new Vector3(${xyz(op.axis)}), ${formatNumber(op.angle)}); // unit axis, rotation angle in radians`,
    );
  } else {
    lines.push(`const q = new Quaternion(${xyzw(op.q)});`);
    if (op.kind === 'rotate') {
      lines.push(
        op.sense === 'passive'
          ? `const rotated = new Vector3(${xyz(op.v)}).applyQuaternion(q.clone().invert()); // q⁻¹ v q: the frame turns`
          : `const rotated = new Vector3(${xyz(op.v)}).applyQuaternion(q); // q v q⁻¹`,
      );
    } else {
      lines.push(`const p = new Quaternion(${xyzw(op.p)});`);
      if (op.kind === 'product') {
        lines.push(
          op.convention === 'jpl'
            ? "const qp = q.clone().premultiply(p); // JPL's q ⊗ p is Hamilton's p q; premultiply(p) sets this = p · this"
            : 'const qp = q.clone().multiply(p); // q p (p acts first); multiply(p) sets this = this · p',
        );
      } else {
        lines.push(
          `const mid = new Quaternion().slerpQuaternions(q, p, ${formatNumber(op.t)}); // the short way: p is flipped when q · p < 0`,
        );
      }
    }
  }
  return { library: 'three', language: 'javascript', code: lines.join('\n'), result };
}

function glMatrixSnippet(op: SnippetOperation): CodeSnippet {
  const lines = [
    "import { quat, vec3 } from 'gl-matrix';",
    '// gl-matrix: a quat is [x, y, z, w] (w last), the result goes into the FIRST argument, and arrays are Float32 (about 7 digits) unless glMatrix.setMatrixArrayType(Array).',
  ];
  const result = RESULT_NAME[op.kind];
  if (op.kind === 'axisAngle') {
    lines.push(
      `const q = quat.setAxisAngle(quat.create(), vec3.fromValues(${xyz(op.axis)}), ${formatNumber(op.angle)}); // unit axis, rotation angle in radians`,
    );
  } else {
    lines.push(`const q = quat.fromValues(${xyzw(op.q)});`);
    if (op.kind === 'rotate') {
      lines.push(`const v = vec3.fromValues(${xyz(op.v)});`);
      lines.push(
        op.sense === 'passive'
          ? 'const rotated = vec3.transformQuat(vec3.create(), v, quat.invert(quat.create(), q)); // q⁻¹ v q: the frame turns'
          : 'const rotated = vec3.transformQuat(vec3.create(), v, q); // q v q⁻¹',
      );
    } else {
      lines.push(`const p = quat.fromValues(${xyzw(op.p)});`);
      if (op.kind === 'product') {
        lines.push(
          op.convention === 'jpl'
            ? "const qp = quat.multiply(quat.create(), p, q); // JPL's q ⊗ p is Hamilton's p q"
            : 'const qp = quat.multiply(quat.create(), q, p); // q p: p acts first',
        );
      } else {
        lines.push(
          `const mid = quat.slerp(quat.create(), q, p, ${formatNumber(op.t)}); // the short way: p is flipped when q · p < 0`,
        );
      }
    }
  }
  return { library: 'gl-matrix', language: 'javascript', code: lines.join('\n'), result };
}
