/**
 * Thick line segments for three's LineMaterial, without instancing.
 *
 * three's Line2 draws each segment as one instance of an 8-vertex quad. SwiftShader, the
 * software WebGL that a machine without a GPU gets, runs an instanced draw instance by instance,
 * so a trace of a few hundred segments cost 5 ms of every frame (measured: the rotation chapter
 * ran at 60 frames/s with its traces hidden and 40 with them shown, at any canvas resolution).
 * Here every segment's quad is written out once, into plain vertex attributes that carry the
 * names LineMaterial's shader reads (instanceStart, instanceEnd), and the whole line is one
 * ordinary indexed draw. The corner layout, the round caps and the width in pixels are
 * LineMaterial's own, so it looks exactly like Line2.
 */
import {
  BufferAttribute,
  BufferGeometry,
  type Camera,
  DynamicDrawUsage,
  Mesh,
  Vector4,
  type WebGLRenderer,
} from 'three';
import type { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';

/** LineSegmentsGeometry's quad: 8 corners (x = side, y = along, with the round caps beyond). */
const CORNERS = [-1, 2, 0, 1, 2, 0, -1, 1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0, -1, -1, 0, 1, -1, 0];
const UVS = [-1, 2, 1, 2, -1, 1, 1, 1, -1, -1, 1, -1, -1, -2, 1, -2];
const TRIANGLES = [0, 2, 1, 2, 3, 1, 2, 4, 3, 4, 5, 3, 4, 6, 5, 6, 7, 5];
/** The same quad without its caps: its middle four corners (y = 1 at the end, 0 at the start). */
const BARE_CORNERS = CORNERS.slice(6, 18);
const BARE_UVS = UVS.slice(4, 12);
const BARE_TRIANGLES = [0, 2, 1, 2, 3, 1];

/** How each segment is drawn. */
export interface FlatSegmentsOptions {
  /**
   * Round caps at both ends of every segment (the default, as Line2 draws them): 8 corners and
   * 6 triangles a segment. Without them a segment is one quad, 4 corners and 2 triangles, a third
   * of the rasteriser's work: for a smooth curve of thin segments, whose joins turn by a few
   * degrees, the caps are not seen.
   */
  readonly caps?: boolean;
}

/** Room for `capacity` segments; the corners, uvs and indices are written once. */
export class FlatSegmentsGeometry extends BufferGeometry {
  readonly capacity: number;
  private readonly starts: BufferAttribute;
  private readonly ends: BufferAttribute;
  private readonly verticesPerSegment: number;
  private readonly indicesPerSegment: number;
  private drawn = 0;

  constructor(capacity: number, { caps = true }: FlatSegmentsOptions = {}) {
    super();
    this.capacity = Math.max(0, Math.floor(capacity));
    const corners = caps ? CORNERS : BARE_CORNERS;
    const uvs = caps ? UVS : BARE_UVS;
    const triangles = caps ? TRIANGLES : BARE_TRIANGLES;
    const perSegment = corners.length / 3;
    this.verticesPerSegment = perSegment;
    this.indicesPerSegment = triangles.length;
    const vertices = this.capacity * perSegment;
    const position = new Float32Array(vertices * 3);
    const uv = new Float32Array(vertices * 2);
    const index =
      vertices > 65535
        ? new Uint32Array(this.capacity * triangles.length)
        : new Uint16Array(this.capacity * triangles.length);
    for (let s = 0; s < this.capacity; s++) {
      position.set(corners, s * perSegment * 3);
      uv.set(uvs, s * perSegment * 2);
      for (let k = 0; k < triangles.length; k++) {
        index[s * triangles.length + k] = s * perSegment + (triangles[k] ?? 0);
      }
    }
    this.setIndex(new BufferAttribute(index, 1));
    this.setAttribute('position', new BufferAttribute(position, 3));
    this.setAttribute('uv', new BufferAttribute(uv, 2));
    this.starts = new BufferAttribute(new Float32Array(vertices * 3), 3).setUsage(DynamicDrawUsage);
    this.ends = new BufferAttribute(new Float32Array(vertices * 3), 3).setUsage(DynamicDrawUsage);
    this.setAttribute('instanceStart', this.starts);
    this.setAttribute('instanceEnd', this.ends);
    this.setDrawRange(0, 0);
  }

  /** Segments drawn now. */
  get segmentCount(): number {
    return this.drawn;
  }

  /**
   * The polyline through the first `count` points (xyz triplets) of `points`: count − 1
   * segments, clamped to the capacity. Only the vertices that changed are uploaded.
   */
  setPolyline(points: Float32Array, count: number): void {
    const segments = Math.max(0, Math.min(Math.floor(count) - 1, this.capacity));
    const starts = this.starts.array as Float32Array;
    const ends = this.ends.array as Float32Array;
    let first = -1;
    let last = -1;
    for (let s = 0; s < segments; s++) {
      const a = 3 * s;
      const base = s * this.verticesPerSegment * 3;
      // Unchanged segments (the trace so far, as it grows) are left as they are.
      if (
        s < this.drawn &&
        starts[base] === points[a] &&
        starts[base + 1] === points[a + 1] &&
        starts[base + 2] === points[a + 2] &&
        ends[base] === points[a + 3] &&
        ends[base + 1] === points[a + 4] &&
        ends[base + 2] === points[a + 5]
      ) {
        continue;
      }
      for (let v = 0; v < this.verticesPerSegment; v++) {
        const o = base + 3 * v;
        starts[o] = points[a] ?? 0;
        starts[o + 1] = points[a + 1] ?? 0;
        starts[o + 2] = points[a + 2] ?? 0;
        ends[o] = points[a + 3] ?? 0;
        ends[o + 1] = points[a + 4] ?? 0;
        ends[o + 2] = points[a + 5] ?? 0;
      }
      if (first < 0) first = s;
      last = s;
    }
    if (first >= 0) {
      const start = first * this.verticesPerSegment * 3;
      const length = (last - first + 1) * this.verticesPerSegment * 3;
      for (const attribute of [this.starts, this.ends]) {
        attribute.clearUpdateRanges();
        attribute.addUpdateRange(start, length);
        attribute.needsUpdate = true;
      }
    }
    this.drawn = segments;
    this.setDrawRange(0, segments * this.indicesPerSegment);
  }
}

const viewport = new Vector4();

/**
 * A mesh that draws FlatSegmentsGeometry with a LineMaterial: it keeps the material's
 * resolution at the viewport's, as Line2 does, and is never hit by pointer rays (its vertex
 * positions are quad corners, not places in the scene).
 */
export class FlatLine extends Mesh<FlatSegmentsGeometry, LineMaterial> {
  override onBeforeRender(renderer: WebGLRenderer, _scene: unknown, _camera: Camera): void {
    renderer.getViewport(viewport);
    this.material.resolution.set(viewport.z, viewport.w);
  }

  override raycast(): void {}
}
