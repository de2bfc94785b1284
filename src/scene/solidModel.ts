/**
 * Solid objects built from primitives in code (no model files), for a scene that turns a real
 * object by q p q⁻¹: a die with dotted faces, and a flat slab. A model is a list of triangles
 * (positions, normals and colours, three floats a vertex); `turnSolid` writes every vertex
 * turned by the core's `rotate` into preallocated buffers, so a playing angle rebuilds nothing.
 */
import { type Quat, rotate, type Vec3, vec3 } from '../quaternion';

export interface SolidModel {
  /** Vertices of the triangles, in the model's own coordinates. */
  readonly positions: Float32Array;
  /** The outward normal of each vertex's face. */
  readonly normals: Float32Array;
  /** Linear RGB in [0, 1] for each vertex. */
  readonly colors: Float32Array;
  /** How many vertices (three per triangle). */
  readonly count: number;
}

type Rgb = readonly [number, number, number];

class Builder {
  private readonly p: number[] = [];
  private readonly n: number[] = [];
  private readonly c: number[] = [];

  /** A flat convex polygon (a fan from its first corner), its corners counter-clockwise seen from `normal`. */
  polygon(corners: readonly Vec3[], normal: Vec3, color: Rgb): void {
    const first = corners[0];
    if (!first) return;
    for (let k = 1; k + 1 < corners.length; k++) {
      for (const v of [first, corners[k], corners[k + 1]]) {
        if (!v) continue;
        this.p.push(v.x, v.y, v.z);
        this.n.push(normal.x, normal.y, normal.z);
        this.c.push(...color);
      }
    }
  }

  build(): SolidModel {
    return {
      positions: new Float32Array(this.p),
      normals: new Float32Array(this.n),
      colors: new Float32Array(this.c),
      count: this.p.length / 3,
    };
  }
}

const at = (o: Vec3, u: Vec3, v: Vec3, a: number, b: number, lift = 0, n = vec3(0, 0, 0)) =>
  vec3(
    o.x + a * u.x + b * v.x + lift * n.x,
    o.y + a * u.y + b * v.y + lift * n.y,
    o.z + a * u.z + b * v.z + lift * n.z,
  );

/** The six faces of a cube: outward normal and two tangents u, v with u × v = normal. */
const FACES: readonly { readonly normal: Vec3; readonly u: Vec3; readonly v: Vec3 }[] = [
  { normal: vec3(0, 0, 1), u: vec3(1, 0, 0), v: vec3(0, 1, 0) },
  { normal: vec3(1, 0, 0), u: vec3(0, 1, 0), v: vec3(0, 0, 1) },
  { normal: vec3(0, 1, 0), u: vec3(0, 0, 1), v: vec3(1, 0, 0) },
  { normal: vec3(0, -1, 0), u: vec3(1, 0, 0), v: vec3(0, 0, 1) },
  { normal: vec3(-1, 0, 0), u: vec3(0, 0, 1), v: vec3(0, 1, 0) },
  { normal: vec3(0, 0, -1), u: vec3(0, 1, 0), v: vec3(1, 0, 0) },
];

/** The pips of 1 to 6 in a face's (u, v) coordinates, in units of a third of the half side. */
const PIPS: readonly (readonly (readonly [number, number])[])[] = [
  [[0, 0]],
  [
    [-1, -1],
    [1, 1],
  ],
  [
    [-1, -1],
    [0, 0],
    [1, 1],
  ],
  [
    [-1, -1],
    [-1, 1],
    [1, -1],
    [1, 1],
  ],
  [
    [-1, -1],
    [-1, 1],
    [0, 0],
    [1, -1],
    [1, 1],
  ],
  [
    [-1, -1],
    [-1, 0],
    [-1, 1],
    [1, -1],
    [1, 0],
    [1, 1],
  ],
];

/** Light tints for the faces 1–6, so that a face can be told at a glance (the pips tell it too). */
const FACE_TINTS: readonly Rgb[] = [
  [0.95, 0.55, 0.5],
  [0.93, 0.93, 0.9],
  [0.55, 0.75, 0.95],
  [0.93, 0.93, 0.9],
  [0.93, 0.93, 0.9],
  [0.6, 0.85, 0.6],
];
const PIP_COLOR: Rgb = [0.08, 0.09, 0.11];
const PIP_SIDES = 10;

/**
 * A die of half side `half` centred at the origin, with pips on every face: 1 on +z, 2 on +x,
 * 3 on +y, 4 on −y, 5 on −x, 6 on −z (opposite faces add up to 7). Faces 1, 3 and 6 are tinted.
 */
export function dieModel(half = 0.5): SolidModel {
  const b = new Builder();
  FACES.forEach((face, index) => {
    const { normal: n, u, v } = face;
    const centre = vec3(n.x * half, n.y * half, n.z * half);
    const tint = FACE_TINTS[index] ?? PIP_COLOR;
    b.polygon(
      [
        at(centre, u, v, -half, -half),
        at(centre, u, v, half, -half),
        at(centre, u, v, half, half),
        at(centre, u, v, -half, half),
      ],
      n,
      tint,
    );
    const step = half / 2;
    const radius = half * 0.16;
    for (const [a, c] of PIPS[index] ?? []) {
      const corners: Vec3[] = [];
      for (let k = 0; k < PIP_SIDES; k++) {
        const angle = (2 * Math.PI * k) / PIP_SIDES;
        corners.push(
          at(
            centre,
            u,
            v,
            a * step + radius * Math.cos(angle),
            c * step + radius * Math.sin(angle),
            half * 0.01,
            n,
          ),
        );
      }
      b.polygon(corners, n, PIP_COLOR);
    }
  });
  return b.build();
}

/** A flat box (a wall or a plate): `size` across in y and z, `thickness` in x, centred at the origin. */
export function slabModel(size: number, thickness: number, color: Rgb): SolidModel {
  const b = new Builder();
  const s = size / 2;
  const d = thickness / 2;
  for (const { normal: n, u, v } of FACES) {
    const extent = (w: Vec3) => Math.abs(w.x) * d + Math.abs(w.y) * s + Math.abs(w.z) * s;
    const depth = extent(n);
    const [hu, hv] = [extent(u), extent(v)];
    const centre = vec3(n.x * depth, n.y * depth, n.z * depth);
    b.polygon(
      [
        at(centre, u, v, -hu, -hv),
        at(centre, u, v, hu, -hv),
        at(centre, u, v, hu, hv),
        at(centre, u, v, -hu, hv),
      ],
      n,
      color,
    );
  }
  return b.build();
}

/** The model's vertex k as a vector. */
export function modelVertex(model: SolidModel, k: number): Vec3 {
  const p = model.positions;
  return vec3(p[3 * k] ?? 0, p[3 * k + 1] ?? 0, p[3 * k + 2] ?? 0);
}

/**
 * Writes the model turned by the unit quaternion q (each vertex v becomes vec(q v q⁻¹), the
 * core's `rotate`) and then moved by `offset` into `positions`, and its turned normals into
 * `normals`. Both buffers hold at least 3 × model.count floats.
 */
export function turnSolid(
  model: SolidModel,
  q: Quat,
  offset: Vec3,
  positions: Float32Array,
  normals: Float32Array,
): void {
  const p = model.positions;
  const n = model.normals;
  for (let k = 0; k < model.count; k++) {
    const i = 3 * k;
    const v = rotate(q, vec3(p[i] ?? 0, p[i + 1] ?? 0, p[i + 2] ?? 0));
    positions[i] = v.x + offset.x;
    positions[i + 1] = v.y + offset.y;
    positions[i + 2] = v.z + offset.z;
    const m = rotate(q, vec3(n[i] ?? 0, n[i + 1] ?? 0, n[i + 2] ?? 0));
    normals[i] = m.x;
    normals[i + 1] = m.y;
    normals[i + 2] = m.z;
  }
}
