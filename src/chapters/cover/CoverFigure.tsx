import { formatDegrees } from '../../components/format';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { COVER_COLORS } from './colors';
import { COVER_TOLERANCE, coverView } from './model';
import { coverState } from './state';

const W = 230;
const H = 200;
const CX = 112;
const CY = 100;
const R = 70;

/** The point at angle φ from 1 (up) towards n (right) on the circle of the plane (1, n). */
const at = (phi: number, r = R) => ({ x: CX + r * Math.sin(phi), y: CY - r * Math.cos(phi) });

/** The arc from 1 round to φ ∈ [0, 2π), as an SVG path (a full circle is two halves). */
function arcPath(phi: number, r: number): string {
  if (phi <= 0) return '';
  const start = at(0, r);
  const end = at(phi, r);
  if (phi > Math.PI) {
    const half = at(Math.PI, r);
    return (
      `M ${start.x} ${start.y} A ${r} ${r} 0 0 1 ${half.x} ${half.y} ` +
      `A ${r} ${r} 0 0 1 ${end.x.toFixed(2)} ${end.y.toFixed(2)}`
    );
  }
  return `M ${start.x} ${start.y} A ${r} ${r} 0 0 1 ${end.x.toFixed(2)} ${end.y.toFixed(2)}`;
}

/**
 * q(φ) = cos φ + n sin φ on its circle, the great circle of S³ in the plane spanned by 1 and n:
 * 1 at the top, −1 at the bottom. The arc so far (φ from 0 to 360°) in q's colour; beside it,
 * the rotation angle 2φ, which is twice as far round.
 */
export function CoverFigure() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const slice = coverState.useLive((s) => s);
  const v = coverView(d, phi, slice);
  // The die turns by q itself; the ball and the belt follow the object at the belt's end,
  // H(1, t) = cos t + n sin t, which is q while it turns 720° (t = φ) and not when t = φ/2.
  const onDie = slice.view === 'die';
  // Turning only 360°, the object's quaternion is not q: it is named q′.
  const isQ = onDie || !slice.half;
  const turn = onDie ? v.phiTurned : v.t;
  const atMinusOne = onDie ? v.qIsMinusOne : 1 + v.object.w < COVER_TOLERANCE;
  const atOne = onDie ? v.qIsOne : 1 - v.object.w < COVER_TOLERANCE;
  const q = at(turn);
  // q's label outside the circle, nudged right of the points 1 and −1 (labelled on the left).
  const label = at(turn, R + 15);
  const minus = at(Math.PI);
  const one = at(0);
  const vars = { phi: formatDegrees(turn), angle: formatDegrees(2 * turn) };
  return (
    <figure className="cover-figure">
      <svg
        viewBox={`0 0 ${W} ${H}`}
        width={W}
        height={H}
        role="img"
        aria-label={t(onDie ? 'cover.figure.alt' : 'cover.figure.altBelt', vars)}
      >
        <line className="cover-axis" x1={CX} y1={CY + R + 14} x2={CX} y2={CY - R - 14} />
        <line className="cover-axis" x1={CX - R - 14} y1={CY} x2={CX + R + 14} y2={CY} />
        <text className="cover-axis-label" x={CX + R + 6} y={CY + 16}>
          n
        </text>
        <circle className="cover-circle" cx={CX} cy={CY} r={R} />
        <path className="cover-arc" d={arcPath(turn, R)} stroke={COVER_COLORS.q} />
        <circle cx={one.x} cy={one.y} r={3.5} className="cover-mark" />
        <text className="cover-point-label" x={one.x - 16} y={one.y - 4}>
          1
        </text>
        <circle cx={minus.x} cy={minus.y} r={3.5} className="cover-mark" />
        <text className="cover-point-label" x={minus.x - 26} y={minus.y + 14}>
          −1
        </text>
        <line className="cover-radius" x1={CX} y1={CY} x2={q.x} y2={q.y} stroke={COVER_COLORS.q} />
        <circle cx={q.x} cy={q.y} r={6} fill={COVER_COLORS.q} />
        <text className="cover-point-label" x={label.x + 2} y={label.y + 5} fill={COVER_COLORS.q}>
          {isQ ? 'q' : 'q′'}
        </text>
      </svg>
      <figcaption>
        <p className="cover-figure-title">
          {t(isQ ? 'cover.figure.title' : 'cover.figure.titleHalf')}
        </p>
        <p className="mono" data-testid="cover-angles" data-turn={turn}>
          {t(onDie ? 'cover.figure.angles' : 'cover.figure.anglesBelt', vars)}
        </p>
        {atMinusOne && (
          <p className="cover-plain" role="status" data-testid="cover-minus-one">
            <Prose text={t('cover.degenerate.minusOne')} />
          </p>
        )}
        {atOne && (
          <p className="hint" data-testid="cover-one">
            {t('cover.degenerate.one')}
          </p>
        )}
      </figcaption>
    </figure>
  );
}
