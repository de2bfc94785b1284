/**
 * The throughput kernels: quaternion multiply and vector rotate, in our core, gl-matrix and
 * three.js. Every library gets the same work, so the comparison is fair:
 * - inputs are prebuilt arrays of the same random unit quaternions and vectors, each in the
 *   library's own type (so no conversion is timed);
 * - each result is consumed whole (all components go into a checksum), so the JIT can drop
 *   neither the call nor any component of it;
 * - in-place libraries write into one reused output, which is how they are meant to be used;
 *   ours returns a fresh object per call (value semantics), which is how ours is used.
 * When an inlined result is summed at once, V8's escape analysis removes our allocation, so
 * "ours, kept" also stores each result in an array: that is the cost when results escape (as
 * into derive's record), and the fair figure against the in-place libraries.
 */
import { quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { Quaternion, Vector3 } from 'three';
import { mul, type Quat, quat, rotate, type Vec3, vec3 } from '../../src/quaternion';
import type { Kernel } from './harness';

/** A small seeded generator (mulberry32), so that every run times the same inputs. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A uniform random point of the unit 3-sphere (normalised 4D Gaussian, Box–Muller). */
function randomUnitQuat(next: () => number): Quat {
  const g = () => Math.sqrt(-2 * Math.log(1 - next())) * Math.cos(2 * Math.PI * next());
  const w = g();
  const x = g();
  const y = g();
  const z = g();
  const len = Math.hypot(w, x, y, z);
  return quat(w / len, x / len, y / len, z / len);
}

function randomUnitVec(next: () => number): Vec3 {
  const q = randomUnitQuat(next);
  const len = Math.hypot(q.x, q.y, q.z);
  return vec3(q.x / len, q.y / len, q.z / len);
}

export interface KernelEntry {
  readonly op: 'multiply' | 'rotate';
  readonly library: 'ours' | 'ours, kept' | 'gl-matrix' | 'three';
  readonly call: string;
  readonly kernel: Kernel;
}

/** Builds every kernel over `size` prebuilt inputs. gl-matrix keeps its default Float32Array. */
export function buildKernels(size: number, seed = 20240601): KernelEntry[] {
  const next = random(seed);
  const a = Array.from({ length: size }, () => randomUnitQuat(next));
  const b = Array.from({ length: size }, () => randomUnitQuat(next));
  const v = Array.from({ length: size }, () => randomUnitVec(next));
  // gl-matrix and three.js store quaternions x, y, z, w: the scalar part is last.
  const glA = a.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.w));
  const glB = b.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.w));
  const glV = v.map((u) => glVec3.fromValues(u.x, u.y, u.z));
  const thA = a.map((q) => new Quaternion(q.x, q.y, q.z, q.w));
  const thB = b.map((q) => new Quaternion(q.x, q.y, q.z, q.w));
  const thV = v.map((u) => new Vector3(u.x, u.y, u.z));
  const glQOut = glQuat.create();
  const glVOut = glVec3.create();
  const thQOut = new Quaternion();
  const thVOut = new Vector3();
  const keptQ: Quat[] = a.slice();
  const keptV: Vec3[] = v.slice();

  const oursMultiply: Kernel = (reps) => {
    let sum = 0;
    for (let r = 0; r < reps; r++) {
      for (let i = 0; i < size; i++) {
        const p = mul(a[i] as Quat, b[i] as Quat);
        sum += p.w + p.x + p.y + p.z;
      }
    }
    return sum;
  };
  const oursMultiplyKept: Kernel = (reps) => {
    let sum = 0;
    for (let r = 0; r < reps; r++) {
      for (let i = 0; i < size; i++) {
        const p = mul(a[i] as Quat, b[i] as Quat);
        keptQ[i] = p;
        sum += p.w + p.x + p.y + p.z;
      }
    }
    return sum;
  };
  const glMultiply: Kernel = (reps) => {
    let sum = 0;
    for (let r = 0; r < reps; r++) {
      for (let i = 0; i < size; i++) {
        const p = glQuat.multiply(glQOut, glA[i] as glQuat, glB[i] as glQuat);
        sum += (p[3] as number) + (p[0] as number) + (p[1] as number) + (p[2] as number);
      }
    }
    return sum;
  };
  const threeMultiply: Kernel = (reps) => {
    let sum = 0;
    for (let r = 0; r < reps; r++) {
      for (let i = 0; i < size; i++) {
        const p = thQOut.multiplyQuaternions(thA[i] as Quaternion, thB[i] as Quaternion);
        sum += p.w + p.x + p.y + p.z;
      }
    }
    return sum;
  };
  const oursRotate: Kernel = (reps) => {
    let sum = 0;
    for (let r = 0; r < reps; r++) {
      for (let i = 0; i < size; i++) {
        const u = rotate(a[i] as Quat, v[i] as Vec3);
        sum += u.x + u.y + u.z;
      }
    }
    return sum;
  };
  const oursRotateKept: Kernel = (reps) => {
    let sum = 0;
    for (let r = 0; r < reps; r++) {
      for (let i = 0; i < size; i++) {
        const u = rotate(a[i] as Quat, v[i] as Vec3);
        keptV[i] = u;
        sum += u.x + u.y + u.z;
      }
    }
    return sum;
  };
  const glRotate: Kernel = (reps) => {
    let sum = 0;
    for (let r = 0; r < reps; r++) {
      for (let i = 0; i < size; i++) {
        const u = glVec3.transformQuat(glVOut, glV[i] as glVec3, glA[i] as glQuat);
        sum += (u[0] as number) + (u[1] as number) + (u[2] as number);
      }
    }
    return sum;
  };
  // applyQuaternion works in place, so the input is copied first: the prebuilt vectors must
  // stay as they are, as with the other two libraries (and as a scene needs them).
  const threeRotate: Kernel = (reps) => {
    let sum = 0;
    for (let r = 0; r < reps; r++) {
      for (let i = 0; i < size; i++) {
        const u = thVOut.copy(thV[i] as Vector3).applyQuaternion(thA[i] as Quaternion);
        sum += u.x + u.y + u.z;
      }
    }
    return sum;
  };

  return [
    { op: 'multiply', library: 'ours', call: 'mul(a, b)', kernel: oursMultiply },
    { op: 'multiply', library: 'ours, kept', call: 'out[i] = mul(a, b)', kernel: oursMultiplyKept },
    { op: 'multiply', library: 'gl-matrix', call: 'quat.multiply', kernel: glMultiply },
    { op: 'multiply', library: 'three', call: 'multiplyQuaternions', kernel: threeMultiply },
    { op: 'rotate', library: 'ours', call: 'rotate(q, v)', kernel: oursRotate },
    { op: 'rotate', library: 'ours, kept', call: 'out[i] = rotate(q, v)', kernel: oursRotateKept },
    { op: 'rotate', library: 'gl-matrix', call: 'vec3.transformQuat', kernel: glRotate },
    { op: 'rotate', library: 'three', call: 'applyQuaternion', kernel: threeRotate },
  ];
}

/**
 * The three libraries compute the same products, so one rep of each kernel of an operation
 * must give the same checksum (up to gl-matrix's float32 rounding). A mismatch means a kernel
 * times something else (say, the factors swapped), and its figure would be meaningless.
 */
export function checkKernelsAgree(entries: readonly KernelEntry[], tolerance = 1e-3): string[] {
  const problems: string[] = [];
  for (const op of ['multiply', 'rotate'] as const) {
    const group = entries.filter((e) => e.op === op);
    const reference = group[0]?.kernel(1) ?? 0;
    for (const e of group.slice(1)) {
      const value = e.kernel(1);
      if (!(Math.abs(value - reference) <= tolerance)) {
        problems.push(`${op}: ${e.library} checksum ${value} differs from ours ${reference}`);
      }
    }
  }
  return problems;
}
