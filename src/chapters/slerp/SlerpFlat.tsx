import { type FlatPoint, flatView, project } from '../../components/flatPicture';
import { useT } from '../../components/useT';
import type { Vec3 } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { useLiveState } from '../../state/live';
import { SLERP_COLORS } from './colors';
import { slerpModel, slerpNow, timeOf } from './model';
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
  const mark = (v: Vec3, label: string, color: string, key: string, hollow = false) => {
    const p = at(v);
    const spot = labelAt(p, label);
    return (
      <g key={key} data-testid={`slerp-flat-${key}`}>
        <circle
          cx={p.x}
          cy={-p.y}
          r={0.035}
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
        {mark(model.ball0, 'q₀', SLERP_COLORS.q0, 'q0', true)}
        {mark(model.ball1, 'q₁', SLERP_COLORS.q1, 'q1', true)}
        {(['short', 'nlerp', 'euler', 'long'] as const).map((m) =>
          mark(now.ballAt[m], t(LABELS[m]), SLERP_COLORS[m], m),
        )}
      </svg>
      <figcaption className="hint">{t('slerp.flat.caption')}</figcaption>
    </figure>
  );
}
