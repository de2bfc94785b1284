import { useId, useRef } from 'react';
import type { Complex } from '../quaternion';
import { PALETTE } from '../scene/palette';
import './PlanePanel.css';
import { type PlacedText, placePlaneTexts } from './planeLabels';

/** The drawing spans [−EXTENT, EXTENT] on both axes, in the plane's own units. */
const EXTENT = 1.32;
const VIEW_BOX = `${-EXTENT} ${-EXTENT} ${2 * EXTENT} ${2 * EXTENT}`;
/** The radius of a turn arc when its caller gives none. */
export const TURN_RADIUS = 0.32;
/** The texts' size (PlanePanel.css) and the points' radius, in the plane's units. */
const TEXT_SIZE = 0.13;
const POINT_RADIUS = 0.035;
/** The fixed texts (the axes' names, the tick 1), as discs that the labels keep off. */
const FIXED_TEXTS = [
  { at: { re: EXTENT - 0.1, im: 0.1 }, r: 0.09 },
  { at: { re: 0.1, im: EXTENT - 0.075 }, r: 0.09 },
  { at: { re: 1.06, im: -0.085 }, r: 0.08 },
];

/** A curve of one plane: samples of (re, im) at `offset` within each 4-number sample. */
export interface PlaneCurve {
  readonly buffer: Float64Array;
  /** 0 for the (w, z) plane, 2 for the (x, y) plane. */
  readonly offset: 0 | 2;
  readonly count: number;
}

export interface PlanePoint {
  readonly id: string;
  readonly label: string;
  readonly color: string;
  readonly value: Complex;
}

/** An arc about the origin from the angle `from` turning by `by` (radians, |by| ≤ π), labelled. */
export interface PlaneArc {
  readonly id: string;
  readonly from: number;
  readonly by: number;
  readonly label: string;
  /** Its stroke and label colour (the panel's turn yellow when absent). */
  readonly color?: string;
  readonly radius?: number;
}

interface PlanePanelProps {
  readonly title: string;
  /** The names of the horizontal and vertical axes, e.g. ['w', 'z']. */
  readonly axes: readonly [string, string];
  readonly points: readonly PlanePoint[];
  readonly trace?: PlaneCurve | null;
  readonly path?: PlaneCurve | null;
  /** The turns to mark, each an arc with its label (none when an angle is undefined). */
  readonly turns: readonly PlaneArc[];
  /** The text alternative: what the panel is, then what it shows now. */
  readonly label: string;
  readonly description: string;
  readonly caption: string;
  readonly testId: string;
}

/** Screen coordinates: the plane's imaginary axis points up, SVG's y points down. */
const sx = (re: number) => re.toFixed(4);
const sy = (im: number) => (-im).toFixed(4);

function polyline(curve: PlaneCurve): string {
  const parts: string[] = [];
  for (let i = 0; i < curve.count; i++) {
    const k = 4 * i + curve.offset;
    parts.push(`${sx(curve.buffer[k] ?? 0)},${sy(curve.buffer[k + 1] ?? 0)}`);
  }
  return parts.join(' ');
}

/** An arc about the origin from angle `from` turning by `by` (|by| ≤ π), counter-clockwise if by > 0. */
function arcPath(from: number, by: number, r: number): string {
  const a = [r * Math.cos(from), r * Math.sin(from)] as const;
  const b = [r * Math.cos(from + by), r * Math.sin(from + by)] as const;
  // On screen y points down, so counter-clockwise is SVG's negative sweep.
  const sweep = by > 0 ? 0 : 1;
  return `M ${sx(a[0])} ${sy(a[1])} A ${r} ${r} 0 0 ${sweep} ${sx(b[0])} ${sy(b[1])}`;
}

/**
 * One 2+2 plane (6.7) as a crisp SVG: the unit circle, the axes, optionally a whole path and a
 * trace, labelled arrows from the origin, and labelled arcs for the turns between them.
 * Controlled: it draws what it is given and computes no quaternion. The planes and rotation
 * chapters both draw with it.
 */
export function PlanePanel(props: PlanePanelProps) {
  const { title, axes, points, trace, path, turns, label, description, caption, testId } = props;
  const id = useId();
  const previous = useRef<number[]>([]);
  // Every text is placed clear of the others, the points and the fixed texts; a turn's label
  // yields to the points' labels.
  const placed = placePlaneTexts(
    [
      ...points.map((pt) => ({
        text: pt.label,
        at: pt.value,
        prefer: Math.hypot(pt.value.re, pt.value.im) > 1e-6 ? pt.value : { re: 1, im: 1 },
        priority: 3,
      })),
      ...turns.map((turn) => {
        const at = turnAnchor(turn);
        return { text: turn.label, at, prefer: at, priority: 2 };
      }),
    ],
    [...points.flatMap(arrowDiscs), ...FIXED_TEXTS],
    EXTENT,
    TEXT_SIZE,
    previous.current,
  );
  return (
    <figure className="planes-panel" data-testid={testId}>
      <figcaption className="planes-panel-title">{title}</figcaption>
      <svg
        viewBox={VIEW_BOX}
        role="img"
        aria-labelledby={`${id}-label`}
        aria-describedby={`${id}-desc`}
        className="planes-svg"
      >
        <title id={`${id}-label`}>{label}</title>
        <desc id={`${id}-desc`}>{description}</desc>
        <g className="planes-grid">
          <line x1={-EXTENT} y1={0} x2={EXTENT} y2={0} />
          <line x1={0} y1={-EXTENT} x2={0} y2={EXTENT} />
          <circle cx={0} cy={0} r={1} />
        </g>
        <text className="planes-axis-label" x={EXTENT - 0.05} y={-0.06} textAnchor="end">
          {axes[0]}
        </text>
        <text className="planes-axis-label" x={0.06} y={-EXTENT + 0.12}>
          {axes[1]}
        </text>
        <text className="planes-tick" x={1.02} y={0.13}>
          1
        </text>
        {path && path.count > 1 && (
          <polyline className="planes-path" points={polyline(path)} stroke={PALETTE.path} />
        )}
        {trace && trace.count > 1 && (
          <polyline className="planes-trace" points={polyline(trace)} stroke={PALETTE.trace} />
        )}
        {turns.map((turn, i) => (
          <TurnArc key={turn.id} turn={turn} labelAt={placed[points.length + i]} />
        ))}
        {points.map((pt, i) => (
          <PlaneArrow key={pt.id} point={pt} labelAt={placed[i]} />
        ))}
      </svg>
      <p className="planes-caption">{caption}</p>
    </figure>
  );
}

/** Discs along an arrow, its tip the largest, so that no label sits on its line. */
function arrowDiscs(pt: PlanePoint): { at: Complex; r: number }[] {
  const { re, im } = pt.value;
  const along = [0.2, 0.35, 0.5, 0.65, 0.8].map((f) => ({
    at: { re: f * re, im: f * im },
    r: 0.02,
  }));
  return [{ at: pt.value, r: POINT_RADIUS }, ...along];
}

/** Where a turn's label belongs: by its arc's middle. */
function turnAnchor(turn: PlaneArc): Complex {
  const r = turn.radius ?? TURN_RADIUS;
  const middle = turn.from + turn.by / 2;
  return { re: r * Math.cos(middle), im: r * Math.sin(middle) };
}

/** A turn's arc and its label where it was placed; `data-turn` holds the turn in radians. */
function TurnArc(props: { readonly turn: PlaneArc; readonly labelAt: PlacedText | undefined }) {
  const { turn, labelAt } = props;
  const at = labelAt ?? { x: turnAnchor(turn).re, y: -turnAnchor(turn).im };
  return (
    <g className="planes-turn" data-testid={`arc-${turn.id}`} data-turn={turn.by}>
      <path
        d={arcPath(turn.from, turn.by, turn.radius ?? TURN_RADIUS)}
        style={turn.color ? { stroke: turn.color } : {}}
      />
      <text
        x={at.x.toFixed(4)}
        y={at.y.toFixed(4)}
        textAnchor="middle"
        dominantBaseline="middle"
        style={turn.color ? { fill: turn.color } : {}}
      >
        {turn.label}
      </text>
    </g>
  );
}

/** An arrow from the origin to a point (a dot when it is 0), with its label where it was placed. */
function PlaneArrow(props: {
  readonly point: PlanePoint;
  readonly labelAt: PlacedText | undefined;
}) {
  const { point, labelAt } = props;
  const { re, im } = point.value;
  const r = Math.hypot(re, im);
  return (
    <g className="planes-point" data-point={point.id}>
      {r > 1e-6 && <line x1={0} y1={0} x2={sx(re)} y2={sy(im)} stroke={point.color} />}
      <circle cx={sx(re)} cy={sy(im)} r={POINT_RADIUS} fill={point.color} />
      <text
        x={(labelAt?.x ?? re).toFixed(4)}
        y={(labelAt?.y ?? -im).toFixed(4)}
        fill={point.color}
        textAnchor="middle"
        dominantBaseline="middle"
      >
        {point.label}
      </text>
    </g>
  );
}
