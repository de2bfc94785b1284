import { type FlatPoint, flatView, project } from '../../components/flatPicture';
import { useT } from '../../components/useT';
import type { Vec3 } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { useLiveState } from '../../state/live';
import { SLERP_COLORS } from './colors';
import { type SlerpModel, type SlerpNow, slerpModel, slerpNow, timeOf } from './model';
import { type SlerpMethod, slerpState } from './state';

/** Half-width of the drawing: the ball's radius 1 and room for the labels. */
const EXTENT = 1.35;
const VIEW = flatView();
const RIM_SAMPLES = 96;
/** A label's height, for stacking labels that would cover one another. */
const LINE = 0.1;
/** About the width of one character of a label, for the same. */
const CHAR = 0.055;

const at = (v: Vec3): FlatPoint => project(VIEW, v);
/** SVG y grows downwards. */
const px = (p: FlatPoint) => `${p.x.toFixed(4)},${(-p.y).toFixed(4)}`;

const DRAWN: readonly { m: SlerpMethod; dash?: string; opacity?: number }[] = [
  { m: 'long', opacity: 0.45 },
  { m: 'euler', dash: '0.02 0.03' },
  { m: 'short' },
];
const LABELS = {
  short: 'slerp.label.short',
  long: 'slerp.label.long',
  nlerp: 'slerp.label.nlerp',
  euler: 'slerp.label.euler',
} as const;

/** A point of the picture: an end (hollow) or a way's point at t (filled). */
export interface FlatMark {
  readonly key: 'q0' | 'q1' | SlerpMethod;
  readonly at: FlatPoint;
  readonly color: string;
  readonly radius: number;
  readonly hollow: boolean;
}

/**
 * The ways' points, in drawing order, each smaller than the one before: at t = 0 and 1 they all
 * sit on an end, and nlerp's sits on slerp's at t = 0.5 too; nested, every one of them shows.
 */
const WAY_RADII: readonly (readonly [SlerpMethod, number])[] = [
  ['nlerp', 0.065],
  ['short', 0.05],
  ['long', 0.04],
  ['euler', 0.03],
];
/** The ends are rings round the ways' points, drawn last: a ring hides nothing inside it. */
const END_RADIUS = 0.08;

/** The picture's points in drawing order: the ways' points, then the ends round them. */
export function flatMarks(model: SlerpModel, now: SlerpNow): FlatMark[] {
  const end = (key: 'q0' | 'q1', v: Vec3): FlatMark => ({
    key,
    at: at(v),
    color: SLERP_COLORS[key],
    radius: END_RADIUS,
    hollow: true,
  });
  return [
    ...WAY_RADII.map(([m, radius]) => ({
      key: m,
      at: at(now.ballAt[m]),
      color: SLERP_COLORS[m],
      radius,
      hollow: false,
    })),
    end('q0', model.ball0),
    end('q1', model.ball1),
  ];
}

/**
 * The ball of rotations drawn flat, for a browser without WebGL: its rim as the starting camera
 * sees it (an orthographic view, so the rim is a circle), the short and long slerp paths and the
 * Euler blend's, each way's point at t (nlerp's on slerp's own path), and the ends q₀ and q₁.
 * It follows every control, like the 3D scene.
 */
export function SlerpFlat() {
  const t = useT();
  const slice = slerpState.useLive((s) => s);
  const time = useLiveState((s) => timeOf(s.phi));
  const model = slerpModel(slice);
  const now = slerpNow(model, time);
  const rim = Array.from({ length: RIM_SAMPLES }, (_, k) => {
    const a = (2 * Math.PI * k) / RIM_SAMPLES;
    return `${Math.cos(a).toFixed(4)},${Math.sin(a).toFixed(4)}`;
  }).join(' ');
  // Labels are placed in drawing order, each moved down below any earlier one it would cover
  // (at t = 0.5 nlerp's point is slerp's own).
  const placed: { x: number; y: number; width: number }[] = [];
  const labelAt = (p: FlatPoint, label: string): FlatPoint => {
    const width = CHAR * label.length;
    let spot = { x: p.x + 0.05, y: p.y + 0.05 };
    const covers = (o: (typeof placed)[number]) =>
      o.x < spot.x + width && spot.x < o.x + o.width && Math.abs(o.y - spot.y) < LINE;
    while (placed.some(covers)) spot = { x: spot.x, y: spot.y - LINE };
    placed.push({ ...spot, width });
    return spot;
  };
  const mark = ({ key, at: p, color, radius, hollow }: FlatMark) => {
    const label = key === 'q0' ? 'q₀' : key === 'q1' ? 'q₁' : t(LABELS[key]);
    const spot = labelAt(p, label);
    return (
      <g key={key} data-testid={`slerp-flat-${key}`}>
        <circle
          cx={p.x}
          cy={-p.y}
          r={radius}
          fill={hollow ? 'none' : color}
          stroke={color}
          strokeWidth={0.012}
        />
        <text x={spot.x} y={-spot.y} fontSize={0.09} fill={color}>
          {label}
        </text>
      </g>
    );
  };
  return (
    <figure className="static-figure">
      <svg
        viewBox={`${-EXTENT} ${-EXTENT} ${2 * EXTENT} ${2 * EXTENT}`}
        role="img"
        aria-label={t('chapter.slerp.alt')}
        data-testid="static-figure"
      >
        <polygon points={rim} fill="none" stroke={PALETTE.axis} strokeWidth={0.008} />
        {DRAWN.flatMap(({ m, dash, opacity = 1 }) =>
          model.balls[m].pieces.map((piece, k) => (
            <polyline
              // biome-ignore lint/suspicious/noArrayIndexKey: a path's pieces in their order
              key={`${m}-${k}`}
              points={piece.map((v) => px(at(v))).join(' ')}
              fill="none"
              stroke={SLERP_COLORS[m]}
              strokeOpacity={opacity}
              strokeWidth={0.018}
              strokeDasharray={dash}
              data-testid={`slerp-flat-path-${m}`}
            />
          )),
        )}
        {flatMarks(model, now).map(mark)}
      </svg>
      <figcaption className="hint">{t('slerp.flat.caption')}</figcaption>
    </figure>
  );
}
