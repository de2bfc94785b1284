/**
 * Where each label of a figure goes, in screen pixels (pure; used by the 3D view's label
 * manager and by 2D figures). Every label has an anchor (the point it names) and a measured box.
 * Its candidate places lie around the anchor in rings: the first ring touches the anchor, the
 * outer ones are further out and are joined to the anchor by a leader line. Labels are placed
 * one by one, the highest priority first; each takes its first candidate that meets no placed
 * label, no obstacle (an arrowhead or a handle, as a disc) and no edge of the view. A label
 * keeps the place it had in the previous frame while that place is free and no nearer ring
 * has room, so labels do not jump about as the figure moves. When no candidate is free, the one
 * with the least overlap is taken.
 */

export interface Point {
  readonly x: number;
  readonly y: number;
}

/** A disc that no label may cover, in the same pixels as the anchors. */
export interface Disc {
  readonly x: number;
  readonly y: number;
  readonly r: number;
}

export interface LabelRequest {
  readonly anchor: Point;
  readonly width: number;
  readonly height: number;
  /** Higher is placed first, so it gets the best place. */
  readonly priority: number;
  /** The direction (any length; zero for none) the label would best lie in from its anchor. */
  readonly prefer?: Point;
  /** The candidate it took in the previous frame, or −1. */
  readonly previous?: number;
}

export interface Placement {
  /** The top-left corner of the label's box. */
  readonly x: number;
  readonly y: number;
  /** Which candidate was taken (pass it back as `previous`). */
  readonly candidate: number;
  /** From the outer rings: the label is joined to its anchor by a line. */
  readonly leader: boolean;
  /** False when every candidate overlapped something and the least bad one was taken. */
  readonly free: boolean;
}

export interface LayoutBounds {
  readonly width: number;
  readonly height: number;
}

/** How far each ring's boxes stand off the anchor, in pixels. Rings past the first have leaders. */
export const RING_GAPS: readonly number[] = [5, 22, 44, 72];
/** Directions per ring, evenly spaced from +x, counter-clockwise on screen (y points down). */
export const DIRECTIONS = 12;
/** Labels keep this far apart from each other, and from obstacles and edges. */
export const MARGIN = 2;

const CANDIDATES = RING_GAPS.length * DIRECTIONS;
const UNIT_X: number[] = [];
const UNIT_Y: number[] = [];
for (let k = 0; k < DIRECTIONS; k++) {
  const a = (2 * Math.PI * k) / DIRECTIONS;
  UNIT_X.push(Math.cos(a));
  UNIT_Y.push(-Math.sin(a));
}

interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** Writes the box of candidate `c` of a label w × h about `anchor` into `out`. */
function cornerInto(out: Rect, anchor: Point, w: number, h: number, c: number): void {
  const ring = Math.floor(c / DIRECTIONS);
  const k = c % DIRECTIONS;
  const ux = UNIT_X[k] ?? 1;
  const uy = UNIT_Y[k] ?? 0;
  // The box's centre stands off so that its nearest side is `gap` from the anchor along u.
  const reach = (RING_GAPS[ring] ?? 0) + (w / 2) * Math.abs(ux) + (h / 2) * Math.abs(uy);
  out.x = anchor.x + ux * reach - w / 2;
  out.y = anchor.y + uy * reach - h / 2;
  out.w = w;
  out.h = h;
}

/** The top-left corner of candidate `c` of a box w × h about `anchor`. */
export function candidateCorner(anchor: Point, w: number, h: number, c: number): Point {
  const box: Rect = { x: 0, y: 0, w, h };
  cornerInto(box, anchor, w, h, c);
  return { x: box.x, y: box.y };
}

function rectOverlap(a: Rect, b: Rect): number {
  const w = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x) + MARGIN;
  const h = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y) + MARGIN;
  return w > 0 && h > 0 ? w * h : 0;
}

function discOverlap(a: Rect, d: Disc): number {
  const nx = Math.max(a.x, Math.min(d.x, a.x + a.w));
  const ny = Math.max(a.y, Math.min(d.y, a.y + a.h));
  const depth = d.r + MARGIN - Math.hypot(d.x - nx, d.y - ny);
  // Weighted as the area of a square of that depth: covering a handle is as bad as a label.
  return depth > 0 ? depth * depth * 4 : 0;
}

function outside(a: Rect, bounds: LayoutBounds): number {
  const across = Math.max(0, -a.x) + Math.max(0, a.x + a.w - bounds.width);
  const down = Math.max(0, -a.y) + Math.max(0, a.y + a.h - bounds.height);
  return across * a.h + down * a.w;
}

/**
 * The direction tried `n`-th (0 ≤ n < DIRECTIONS) for a preferred direction: the nearest first,
 * then alternately its neighbours on the nearer side and the farther one. No preference: +x first.
 */
function directionTried(prefer: Point | undefined, n: number): number {
  const px = prefer?.x ?? 0;
  const py = prefer?.y ?? 0;
  const step = (2 * Math.PI) / DIRECTIONS;
  // Screen y points down; directions count counter-clockwise as seen.
  const angle = Math.hypot(px, py) > 1e-9 ? Math.atan2(-py, px) / step : 0;
  const nearest = Math.round(angle);
  const side = angle >= nearest ? 1 : -1;
  const ring = Math.ceil(n / 2);
  const offset = n === 0 ? 0 : n % 2 === 1 ? side * ring : -side * ring;
  return (((nearest + offset) % DIRECTIONS) + DIRECTIONS) % DIRECTIONS;
}

/**
 * Places every label (see the module comment). Deterministic: the same requests give the same
 * placements, in the order of `labels`. Labels of equal priority are placed in the given order.
 * A box of zero size (not measured yet) is placed at its first candidate and blocks nothing.
 */
export function layoutLabels(
  labels: readonly LabelRequest[],
  obstacles: readonly Disc[],
  bounds: LayoutBounds,
): Placement[] {
  const order = labels.map((_, i) => i);
  order.sort((a, b) => (labels[b]?.priority ?? 0) - (labels[a]?.priority ?? 0) || a - b);
  const placed: Rect[] = [];
  const result: Placement[] = new Array(labels.length);
  const box: Rect = { x: 0, y: 0, w: 0, h: 0 };
  const cost = (label: LabelRequest, c: number): number => {
    cornerInto(box, label.anchor, label.width, label.height, c);
    let total = outside(box, bounds);
    for (const other of placed) total += rectOverlap(box, other);
    for (const disc of obstacles) total += discOverlap(box, disc);
    return total;
  };
  for (const i of order) {
    const label = labels[i] as LabelRequest;
    let best = directionTried(label.prefer, 0);
    let bestCost = Number.POSITIVE_INFINITY;
    if (label.width > 0 && label.height > 0) {
      search: for (let ring = 0; ring < RING_GAPS.length; ring++)
        for (let n = 0; n < DIRECTIONS; n++) {
          const c = ring * DIRECTIONS + directionTried(label.prefer, n);
          const value = cost(label, c);
          if (value < bestCost) {
            best = c;
            bestCost = value;
          }
          if (value === 0) break search;
        }
      const previous = label.previous ?? -1;
      if (
        bestCost === 0 &&
        previous >= 0 &&
        previous < CANDIDATES &&
        previous !== best &&
        Math.floor(previous / DIRECTIONS) <= Math.floor(best / DIRECTIONS) &&
        cost(label, previous) === 0
      )
        best = previous;
    } else bestCost = 0;
    const corner = candidateCorner(label.anchor, label.width, label.height, best);
    if (label.width > 0 && label.height > 0)
      placed.push({ x: corner.x, y: corner.y, w: label.width, h: label.height });
    result[i] = {
      x: corner.x,
      y: corner.y,
      candidate: best,
      leader: best >= DIRECTIONS,
      free: bestCost === 0,
    };
  }
  return result;
}

/** The end of a leader line on the label's box: the point of the box nearest the anchor. */
export function leaderEnd(anchor: Point, placement: Placement, w: number, h: number): Point {
  return {
    x: Math.max(placement.x, Math.min(anchor.x, placement.x + w)),
    y: Math.max(placement.y, Math.min(anchor.y, placement.y + h)),
  };
}
