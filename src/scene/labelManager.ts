/**
 * The one place that lays out the 3D view's labels (DOM text over the canvas). Labels and
 * obstacles (arrowheads, handles) register here; after each drawn frame, `layoutSceneLabels`
 * projects their anchors, and when anything moved (or the camera, the view's size, a label's
 * text or its visibility changed) runs the layout of ./labelLayout.ts and moves the spans in
 * place. No store write, no React render: a frame where nothing moved costs one projection
 * per label.
 */
import { type Camera, type Object3D, Vector3 } from 'three';
import { type Disc, type LabelRequest, layoutLabels, leaderEnd } from './labelLayout';

export interface SceneLabelEntry {
  readonly el: HTMLElement;
  /** The line from the anchor to a label placed out in an outer ring. */
  readonly leader: HTMLElement;
  readonly anchor: Object3D;
  priority: number;
  /** The measured box, valid while `measured` (cleared by a change of text or style). */
  width: number;
  height: number;
  measured: boolean;
  previous: number;
  transform: string;
  leaderTransform: string;
  shown: boolean;
  leaderShown: boolean;
  /** The leader shown now, from the anchor to the label, in CSS pixels of the view. */
  line: { x1: number; y1: number; x2: number; y2: number } | null;
}

interface Obstacle {
  readonly object: Object3D;
  /** In the object's own units (scaled with it). */
  readonly radius: number;
}

interface Pin {
  readonly el: HTMLElement;
  readonly object: Object3D;
  transform: string;
  shown: boolean;
}

const labels = new Set<SceneLabelEntry>();
const pins = new Set<Pin>();
const obstacles = new Set<Obstacle>();
let dirty = true;

/** Adds a label to the layout; returns its removal. */
export function addSceneLabel(entry: SceneLabelEntry): () => void {
  labels.add(entry);
  dirty = true;
  return () => {
    labels.delete(entry);
    dirty = true;
  };
}

/** A label's text or style changed: it is measured again before the next layout. */
export function remeasure(entry: SceneLabelEntry): void {
  entry.measured = false;
  dirty = true;
}

/** Adds a disc that no label may cover: `radius` about the object's origin. */
export function addLabelObstacle(object: Object3D, radius: number): () => void {
  const obstacle = { object, radius };
  obstacles.add(obstacle);
  dirty = true;
  return () => {
    obstacles.delete(obstacle);
    dirty = true;
  };
}

/**
 * Keeps a DOM element centred on an object's point of the view (a handle's focus ring), and
 * hidden while the object is. Returns its removal.
 */
export function addScenePin(el: HTMLElement, object: Object3D): () => void {
  const pin: Pin = { el, object, transform: '', shown: true };
  pins.add(pin);
  dirty = true;
  return () => {
    pins.delete(pin);
    dirty = true;
  };
}

/** True when the object and all its ancestors are visible. */
/** The discs the shown obstacles (arrowheads, knobs) cover on a screen of this size. */
function obstacleDiscs(camera: Camera, width: number, height: number): Disc[] {
  const discs: Disc[] = [];
  side.setFromMatrixColumn(camera.matrixWorld, 0);
  for (const { object, radius } of obstacles) {
    if (!isShown(object)) continue;
    v.setFromMatrixPosition(object.matrixWorld);
    const r = radius * scale.setFromMatrixScale(object.matrixWorld).x;
    edge.copy(side).multiplyScalar(r).add(v);
    toScreen(v, camera, width, height);
    if (v.z >= 1) continue;
    toScreen(edge, camera, width, height);
    discs.push({ x: v.x, y: v.y, r: Math.hypot(edge.x - v.x, edge.y - v.y) });
  }
  return discs;
}

function isShown(object: Object3D): boolean {
  for (let o: Object3D | null = object; o; o = o.parent) if (!o.visible) return false;
  return true;
}

const v = new Vector3();
const side = new Vector3();
const scale = new Vector3();
const edge = new Vector3();
/** What the last layout was made from: anchors, then obstacles, then the origin and the size. */
let inputs: number[] = [];
let next: number[] = [];

/** Projects a world point to CSS pixels of a view `width` × `height`; z > 1 is behind the camera. */
function toScreen(p: Vector3, camera: Camera, width: number, height: number): void {
  p.project(camera);
  p.set(((p.x + 1) / 2) * width, ((1 - p.y) / 2) * height, p.z);
}

/**
 * Lays out every registered label for the frame just drawn (the world matrices and the camera
 * are those of that frame). `shown` is the user's "labels" switch.
 */
export function layoutSceneLabels(
  camera: Camera,
  width: number,
  height: number,
  shown: boolean,
): void {
  next.length = 0;
  const visible: SceneLabelEntry[] = [];
  const anchors: number[] = [];
  for (const entry of labels) {
    const on = shown && isShown(entry.anchor);
    v.setFromMatrixPosition(entry.anchor.matrixWorld);
    toScreen(v, camera, width, height);
    if (on && v.z < 1) {
      visible.push(entry);
      anchors.push(v.x, v.y);
      next.push(v.x, v.y);
      if (!entry.measured) dirty = true;
    } else next.push(Number.NaN);
  }
  const discs = obstacleDiscs(camera, width, height);
  for (const d of discs) next.push(d.x, d.y);
  for (const pin of pins) {
    v.setFromMatrixPosition(pin.object.matrixWorld);
    toScreen(v, camera, width, height);
    const on = isShown(pin.object) && v.z < 1;
    next.push(on ? v.x : Number.NaN, v.y);
  }
  v.set(0, 0, 0);
  toScreen(v, camera, width, height);
  const origin = { x: v.x, y: v.y };
  next.push(origin.x, origin.y, width, height);
  if (!dirty && sameInputs(inputs, next)) return;
  dirty = false;
  [inputs, next] = [next, inputs];

  placePins(camera, width, height);
  for (const entry of labels) if (!visible.includes(entry)) hide(entry);
  const requests: LabelRequest[] = visible.map((entry, i) => {
    if (!entry.measured) measure(entry);
    const x = anchors[2 * i] ?? 0;
    const y = anchors[2 * i + 1] ?? 0;
    return {
      anchor: { x, y },
      width: entry.width,
      height: entry.height,
      priority: entry.priority,
      prefer: { x: x - origin.x, y: y - origin.y },
      previous: entry.previous,
    };
  });
  const placed = layoutLabels(requests, discs, { width, height });
  placed.forEach((p, i) => {
    const entry = visible[i] as SceneLabelEntry;
    const request = requests[i] as LabelRequest;
    entry.previous = p.candidate;
    show(entry.el, entry, 'shown');
    const transform = `translate(${p.x.toFixed(1)}px, ${p.y.toFixed(1)}px)`;
    if (transform !== entry.transform) {
      entry.el.style.transform = transform;
      entry.transform = transform;
    }
    if (!p.leader) {
      hideLeader(entry);
      return;
    }
    const end = leaderEnd(request.anchor, p, request.width, request.height);
    const dx = end.x - request.anchor.x;
    const dy = end.y - request.anchor.y;
    const leader =
      `translate(${request.anchor.x.toFixed(1)}px, ${request.anchor.y.toFixed(1)}px) ` +
      `rotate(${Math.atan2(dy, dx).toFixed(3)}rad) scaleX(${Math.hypot(dx, dy).toFixed(1)})`;
    entry.line = { x1: request.anchor.x, y1: request.anchor.y, x2: end.x, y2: end.y };
    show(entry.leader, entry, 'leaderShown');
    if (leader !== entry.leaderTransform) {
      entry.leader.style.transform = leader;
      entry.leaderTransform = leader;
    }
  });
}

function placePins(camera: Camera, width: number, height: number): void {
  for (const pin of pins) {
    v.setFromMatrixPosition(pin.object.matrixWorld);
    toScreen(v, camera, width, height);
    const on = isShown(pin.object) && v.z < 1;
    if (on !== pin.shown) {
      pin.el.style.display = on ? '' : 'none';
      pin.shown = on;
    }
    const transform = `translate(${v.x.toFixed(1)}px, ${v.y.toFixed(1)}px) translate(-50%, -50%)`;
    if (on && transform !== pin.transform) {
      pin.el.style.transform = transform;
      pin.transform = transform;
    }
  }
}

function sameInputs(a: readonly number[], b: readonly number[]): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) {
    const x = a[i] as number;
    const y = b[i] as number;
    if (Number.isNaN(x) ? !Number.isNaN(y) : !(Math.abs(x - y) < 0.05)) return false;
  }
  return true;
}

function measure(entry: SceneLabelEntry): void {
  show(entry.el, entry, 'shown');
  const box = entry.el.getBoundingClientRect();
  entry.width = Math.ceil(box.width);
  entry.height = Math.ceil(box.height);
  entry.measured = true;
}

function show(el: HTMLElement, entry: SceneLabelEntry, flag: 'shown' | 'leaderShown'): void {
  if (entry[flag]) return;
  el.style.display = '';
  entry[flag] = true;
}

function hideLeader(entry: SceneLabelEntry): void {
  entry.line = null;
  if (!entry.leaderShown) return;
  entry.leader.style.display = 'none';
  entry.leaderShown = false;
}

function hide(entry: SceneLabelEntry): void {
  hideLeader(entry);
  if (!entry.shown) return;
  entry.el.style.display = 'none';
  entry.shown = false;
}

/** A label as the PNG export draws it: its box's top-left corner and its leader, if any. */
export interface ExportedLabel {
  readonly el: HTMLElement;
  readonly x: number;
  readonly y: number;
  readonly height: number;
  readonly line: { x1: number; y1: number; x2: number; y2: number } | null;
}

/**
 * The labels laid out afresh for a view of `width` × `height` CSS pixels seen by `camera` (the
 * export's own size and aspect), without moving the spans on screen. Only labels measured on
 * screen take part: their size is known. `shown` is the user's "labels" switch.
 */
export function labelsForExport(
  camera: Camera,
  width: number,
  height: number,
  shown: boolean,
): ExportedLabel[] {
  if (!shown) return [];
  const visible: SceneLabelEntry[] = [];
  const anchors: { x: number; y: number }[] = [];
  for (const entry of labels) {
    if (!entry.measured || !isShown(entry.anchor)) continue;
    v.setFromMatrixPosition(entry.anchor.matrixWorld);
    toScreen(v, camera, width, height);
    if (v.z >= 1) continue;
    visible.push(entry);
    anchors.push({ x: v.x, y: v.y });
  }
  const discs = obstacleDiscs(camera, width, height);
  v.set(0, 0, 0);
  toScreen(v, camera, width, height);
  const origin = { x: v.x, y: v.y };
  const requests: LabelRequest[] = visible.map((entry, i) => {
    const anchor = anchors[i] ?? origin;
    return {
      anchor,
      width: entry.width,
      height: entry.height,
      priority: entry.priority,
      prefer: { x: anchor.x - origin.x, y: anchor.y - origin.y },
      previous: -1,
    };
  });
  return layoutLabels(requests, discs, { width, height }).map((p, i) => {
    const request = requests[i] as LabelRequest;
    const end = p.leader ? leaderEnd(request.anchor, p, request.width, request.height) : null;
    return {
      el: (visible[i] as SceneLabelEntry).el,
      x: p.x,
      y: p.y,
      height: request.height,
      line: end ? { x1: request.anchor.x, y1: request.anchor.y, x2: end.x, y2: end.y } : null,
    };
  });
}
