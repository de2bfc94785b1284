/**
 * Where the texts of a 2+2 plane go: the labels of q, p and qp beside their points and the
 * turns' labels beside their arcs, clear of each other, of the points and of the fixed texts (the
 * axes' names and the tick 1). The layout of ../scene/labelLayout.ts, run in the plane's
 * units scaled by SCALE so that its gaps (in pixels) fit text of 13 "pixels".
 */
import type { Complex } from '../quaternion';
import { type Disc, type LabelRequest, layoutLabels } from '../scene/labelLayout';

/** Layout units per plane unit: the panels' text (0.13 units) is then 13 high. */
const SCALE = 100;
/** Text is about this wide per character, in units of its size (bold system sans, generous). */
const CHAR_WIDTH = 0.64;
const LINE_HEIGHT = 1.25;

export interface PlaneText {
  readonly text: string;
  /** The point it names, in the plane's units. */
  readonly at: Complex;
  /** The direction it would best lie in from that point. */
  readonly prefer: Complex;
  readonly priority: number;
}

/** Where a text's middle goes, in the SVG's units (the plane's, with y pointing down). */
export interface PlacedText {
  readonly x: number;
  readonly y: number;
}

/**
 * Places `texts` in a plane drawn over [−extent, extent]², with text of height `size`, clear of
 * `points` (radius `pointRadius`) and of `fixed` discs; `previous` holds the last choices and is
 * updated, so that the labels keep their places while they can.
 */
export function placePlaneTexts(
  texts: readonly PlaneText[],
  obstacles: readonly { readonly at: Complex; readonly r: number }[],
  extent: number,
  size: number,
  previous: number[],
): PlacedText[] {
  const toLayout = (c: Complex) => ({ x: (c.re + extent) * SCALE, y: (extent - c.im) * SCALE });
  const h = size * LINE_HEIGHT * SCALE;
  const requests: LabelRequest[] = texts.map((t, i) => ({
    anchor: toLayout(t.at),
    width: [...t.text].length * CHAR_WIDTH * size * SCALE,
    height: h,
    priority: t.priority,
    prefer: { x: t.prefer.re, y: -t.prefer.im },
    previous: previous[i] ?? -1,
  }));
  const discs: Disc[] = obstacles.map((o) => ({ ...toLayout(o.at), r: o.r * SCALE }));
  const bounds = { width: 2 * extent * SCALE, height: 2 * extent * SCALE };
  return layoutLabels(requests, discs, bounds).map((p, i) => {
    previous[i] = p.candidate;
    const r = requests[i] as LabelRequest;
    return {
      x: (p.x + r.width / 2) / SCALE - extent,
      y: (p.y + r.height / 2) / SCALE - extent,
    };
  });
}
