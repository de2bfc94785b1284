/** Pixel geometry of the complex plane: the mapping from the plane to the SVG, and arc paths. */
import type { Complex } from '../../quaternion';

/** How the plane sits in the SVG: the origin's pixel position and pixels per unit. */
export interface PlaneFrame {
  /** The half-width the frame was made to show, in units of the plane. */
  readonly extent: number;
  readonly width: number;
  readonly height: number;
  readonly cx: number;
  readonly cy: number;
  readonly scale: number;
}

/** A frame that shows at least ±extent in both directions in a width × height box. */
export function planeFrame(width: number, height: number, extent: number): PlaneFrame {
  return {
    extent,
    width,
    height,
    cx: width / 2,
    cy: height / 2,
    scale: Math.max(1, Math.min(width, height) / 2 / extent),
  };
}

export function toPx(f: PlaneFrame, z: Complex): { x: number; y: number } {
  return { x: f.cx + z.re * f.scale, y: f.cy - z.im * f.scale };
}

export function fromPx(f: PlaneFrame, x: number, y: number): Complex {
  return { re: (x - f.cx) / f.scale, im: (f.cy - y) / f.scale };
}

/** True when z lies inside the drawn box, with a margin of `margin` pixels. */
export function insideView(f: PlaneFrame, z: Complex, margin = 8): boolean {
  const { x, y } = toPx(f, z);
  return x >= margin && x <= f.width - margin && y >= margin && y <= f.height - margin;
}

/**
 * An SVG path of the arc of radius `radius` pixels about the origin, from angle `from` to
 * `to` (radians, counter-clockwise positive; any sweep, up to whole turns), as a polyline with
 * a vertex every 3° or less. Empty for a sweep below 1e−9.
 */
export function arcPath(f: PlaneFrame, radius: number, from: number, to: number): string {
  const sweep = to - from;
  if (!(Math.abs(sweep) > 1e-9)) return '';
  const steps = Math.max(2, Math.ceil(Math.abs(sweep) / ((3 * Math.PI) / 180)));
  const parts: string[] = [];
  for (let i = 0; i <= steps; i++) {
    const a = from + (sweep * i) / steps;
    const x = f.cx + radius * Math.cos(a);
    const y = f.cy - radius * Math.sin(a);
    parts.push(`${i === 0 ? 'M' : 'L'}${x.toFixed(2)} ${y.toFixed(2)}`);
  }
  return parts.join(' ');
}

/** Where to put the label of an arc: just outside its middle. */
export function arcLabelAt(f: PlaneFrame, radius: number, from: number, to: number) {
  const mid = (from + to) / 2;
  return { x: f.cx + radius * Math.cos(mid), y: f.cy - radius * Math.sin(mid) };
}

/** The grid spacing for an extent: lines every unit up to ±6, every two units beyond. */
export function gridStep(extent: number): number {
  return extent > 6 ? 2 : 1;
}

/** Arc radius in pixels: a fraction of the unit circle, but never crowded into the origin. */
export function arcRadius(f: PlaneFrame, fraction: number): number {
  return Math.max(fraction * f.scale, 60 * fraction);
}
