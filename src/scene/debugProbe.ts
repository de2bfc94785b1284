/**
 * What `window.__qgDebug` (./debugHook.ts) reads from a mounted canvas: its renderer, its scene
 * and its camera. It uses three.js, so it lives with the canvas (DebugHook.tsx hands it over)
 * and the page's first script, which defines the hook, stays free of three.js.
 */
import { type Camera, type Mesh, type Object3D, Sphere, Vector3, type WebGLRenderer } from 'three';

let current: {
  readonly gl: WebGLRenderer;
  readonly scene: Object3D;
  readonly camera: Camera;
} | null = null;
const point = new Vector3();
const edge = new Vector3();
const bounds = new Sphere();

/** Called by the canvas: the renderer and the scene the hook reports on (null when it unmounts). */
export function setDebugRenderer(renderer: typeof current): void {
  current = renderer;
}

/** How many numbers in the scene's vertex buffers and transforms are not finite. */
function nonFinite(scene: Object3D): number {
  let count = 0;
  const scan = (values: ArrayLike<number>) => {
    for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i] ?? 0)) count++;
  };
  scene.traverse((object) => {
    scan(object.matrixWorld.elements);
    const geometry = (object as { geometry?: { attributes?: Record<string, unknown> } }).geometry;
    for (const attribute of Object.values(geometry?.attributes ?? {})) {
      const a = attribute as { array?: ArrayLike<number>; data?: { array: ArrayLike<number> } };
      scan(a.data?.array ?? a.array ?? []);
    }
  });
  return count;
}

/** The colours of the visible objects' materials, as sorted distinct '#rrggbb'. */
function colours(scene: Object3D): string[] {
  const seen = new Set<string>();
  scene.traverseVisible((object) => {
    const material = (object as { material?: unknown }).material;
    for (const m of Array.isArray(material) ? material : [material]) {
      const color = (m as { color?: { getHexString?: () => string } } | undefined)?.color;
      if (color?.getHexString) seen.add(`#${color.getHexString()}`);
    }
  });
  return [...seen].sort();
}

/** Where the scene object named `name` is drawn, in CSS pixels of the page; null if absent. */
function screenPoint(name: string): { x: number; y: number } | null {
  const object = current?.scene.getObjectByName(name);
  if (!current || !object) return null;
  object.getWorldPosition(point).project(current.camera);
  const box = current.gl.domElement.getBoundingClientRect();
  return {
    x: box.left + ((point.x + 1) / 2) * box.width,
    y: box.top + ((1 - point.y) / 2) * box.height,
  };
}

/**
 * Where the scene object named `name` is, in the coordinates the scene is drawn in (those of its
 * still coordinate axes, so in the q-frame n's tip is along +z); null if absent.
 */
function worldPoint(name: string): { x: number; y: number; z: number } | null {
  const object = current?.scene.getObjectByName(name);
  if (!object) return null;
  object.getWorldPosition(point);
  return { x: point.x, y: point.y, z: point.z };
}

const tipPoint = new Vector3();
const originPoint = new Vector3();
const right = new Vector3();

/**
 * How the arrow from the origin named `tip <label>` (scene/Arrow.tsx) is drawn: its tip and
 * the origin in CSS pixels of the page, its length in scene units, and how many pixels a unit
 * across the line of sight spans at the origin. Null if there is no such arrow.
 */
function arrowOnScreen(name: string) {
  const object = current?.scene.getObjectByName(`tip ${name}`);
  if (!current || !object) return null;
  const { camera, gl } = current;
  const box = gl.domElement.getBoundingClientRect();
  const toPage = (p: Vector3) => {
    p.project(camera);
    return { x: box.left + ((p.x + 1) / 2) * box.width, y: box.top + ((1 - p.y) / 2) * box.height };
  };
  object.getWorldPosition(tipPoint);
  const length = tipPoint.length();
  const tip = toPage(tipPoint);
  const origin = toPage(originPoint.set(0, 0, 0));
  right.setFromMatrixColumn(camera.matrixWorld, 0).normalize();
  const across = toPage(right);
  return {
    tip,
    origin,
    length,
    pixelsPerUnit: Math.hypot(across.x - origin.x, across.y - origin.y),
  };
}

/** True when the object and all its ancestors are visible. */
function isShown(object: Object3D): boolean {
  for (let o: Object3D | null = object; o; o = o.parent) if (!o.visible) return false;
  return true;
}

/**
 * The discs, in CSS pixels of the page, that the visible meshes tagged `userData.kind === kind`
 * ('arrowhead', 'handle') cover: each its geometry's bounding sphere, projected.
 */
function screenDiscs(kind: string): { name: string; x: number; y: number; r: number }[] {
  if (!current) return [];
  const { gl, scene, camera } = current;
  const box = gl.domElement.getBoundingClientRect();
  const toPage = (v: Vector3) => {
    v.project(camera);
    return { x: box.left + ((v.x + 1) / 2) * box.width, y: box.top + ((1 - v.y) / 2) * box.height };
  };
  const found: { name: string; x: number; y: number; r: number }[] = [];
  scene.traverse((object) => {
    const mesh = object as Mesh;
    if (mesh.userData.kind !== kind || !mesh.geometry || !isShown(mesh)) return;
    mesh.geometry.computeBoundingSphere();
    if (!mesh.geometry.boundingSphere) return;
    bounds.copy(mesh.geometry.boundingSphere).applyMatrix4(mesh.matrixWorld);
    edge
      .setFromMatrixColumn(camera.matrixWorld, 0)
      .multiplyScalar(bounds.radius)
      .add(bounds.center);
    const c = toPage(point.copy(bounds.center));
    const e = toPage(edge);
    found.push({ name: mesh.name, x: c.x, y: c.y, r: Math.hypot(e.x - c.x, e.y - c.y) });
  });
  return found;
}

/** The labels over the 3D view that are shown now: their text and their boxes in the page. */
function labelBoxes(): { text: string; x: number; y: number; width: number; height: number }[] {
  const parent = current?.gl.domElement.parentElement;
  if (!parent) return [];
  return [...parent.querySelectorAll<HTMLElement>('.scene-label')]
    .filter((el) => el.checkVisibility() && el.textContent)
    .map((el) => {
      const r = el.getBoundingClientRect();
      return { text: el.textContent ?? '', x: r.left, y: r.top, width: r.width, height: r.height };
    });
}

/** What the hook reports while a canvas is mounted (and, before one is, what is true then). */
export const debugProbe = {
  memory: () => (current ? { ...current.gl.info.memory } : { geometries: 0, textures: 0 }),
  render: () => (current ? { ...current.gl.info.render } : { frame: 0, calls: 0 }),
  /** The shader programs compiled so far, as `material type:cache key`. */
  programs: () => (current?.gl.info.programs ?? []).map((p) => `${p.name}:${p.cacheKey}`),
  /** The canvas's pixel ratio now (it drops while an angle plays on a slow machine). */
  pixelRatio: () => current?.gl.getPixelRatio() ?? window.devicePixelRatio,
  nonFinite: () => (current ? nonFinite(current.scene) : 0),
  colours: () => (current ? colours(current.scene) : []),
  screenPoint,
  worldPoint,
  arrowOnScreen,
  screenDiscs,
  labelBoxes,
};

export type DebugProbe = typeof debugProbe;
