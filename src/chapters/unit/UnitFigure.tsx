import { formatAngle, formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { UNIT_COLORS } from './colors';
import { signText, unitView } from './model';
import { useNegate } from './state';

const W = 250;
const H = 190;
const CX = 118;
const CY = 95;
const R = 72;
const ARC = 24;

/** The point (along n, q₀) of the plane spanned by 1 and n, in SVG coordinates. */
const at = (along: number, q0: number) => ({ x: CX + R * along, y: CY - R * q0 });

/** The arc of the angle φ, from the q₀ axis (up) towards +n (right), as an SVG path. */
function anglePath(phi: number): string {
  const end = { x: CX + ARC * Math.sin(phi), y: CY - ARC * Math.cos(phi) };
  const large = Math.abs(phi) > Math.PI ? 1 : 0;
  const sweep = phi >= 0 ? 1 : 0;
  return `M ${CX} ${CY - ARC} A ${ARC} ${ARC} 0 ${large} ${sweep} ${end.x.toFixed(2)} ${end.y.toFixed(2)}`;
}

/**
 * The 3+1 figure: the scalar part beside the ball. In the plane spanned by 1 and n, the unit
 * quaternions cos φ + n sin φ form the unit circle; q is the point at angle φ from the q₀ axis.
 * Across is vec q · n (the point's place on the ball's diameter), up is q₀. Over one point of
 * the ball there are two choices of q₀, ±√(1 − |vec q|²); −q is the opposite point, φ + 180°.
 */
export function UnitFigure() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const negate = useNegate();
  const v = unitView(d);
  const q = at(v.alongN, d.q.w);
  const other = at(v.alongN, -d.q.w);
  const minus = at(-v.alongN, -d.q.w);
  const q0 = `${signText(v.ball.sign)}${formatNumber(v.ball.scalarSize)}`;
  return (
    <figure className="unit-figure">
      <svg
        viewBox={`0 0 ${W} ${H}`}
        width={W}
        height={H}
        role="img"
        aria-label={t('unit.figure.alt', {
          phi: formatAngle(phi),
          q0,
          r: formatNumber(v.ball.radius),
        })}
      >
        <line className="unit-axis" x1={CX - R - 16} y1={CY} x2={CX + R + 16} y2={CY} />
        <line className="unit-axis" x1={CX} y1={CY + R + 12} x2={CX} y2={CY - R - 12} />
        <text className="unit-axis-label" x={CX + 6} y={CY - R - 2}>
          q₀
        </text>
        <text className="unit-axis-label" x={CX + R + 4} y={CY + 14}>
          {/* The vector part in bold, as vectors are written: never a raw "vec". */}
          <tspan fontWeight="bold">q</tspan>·<tspan fontWeight="bold">n</tspan>
        </text>
        <circle className="unit-circle" cx={CX} cy={CY} r={R} />
        {/* The two choices of q₀ over the same point of the ball. */}
        <line className="unit-choice" x1={q.x} y1={other.y} x2={q.x} y2={q.y} />
        <circle
          className="unit-other"
          cx={other.x}
          cy={other.y}
          r={4.5}
          stroke={UNIT_COLORS.otherSign}
        />
        <text
          className="unit-point-label"
          data-testid="unit-point-otherSign"
          x={other.x + 8}
          y={other.y + (d.q.w > 0 ? 14 : -6)}
          fill={UNIT_COLORS.otherSign}
        >
          −q̄
        </text>
        <line className="unit-part" x1={CX} y1={CY} x2={CX} y2={q.y} stroke={UNIT_COLORS.q} />
        <line className="unit-part" x1={CX} y1={CY} x2={q.x} y2={CY} stroke={UNIT_COLORS.q} />
        <line className="unit-drop" x1={q.x} y1={q.y} x2={CX} y2={q.y} />
        <path className="unit-angle" d={anglePath(phi)} />
        <text
          className="unit-angle-label"
          x={CX + (ARC + 9) * Math.sin(phi / 2) - 4}
          y={CY - (ARC + 9) * Math.cos(phi / 2) + 4}
        >
          φ
        </text>
        {negate && (
          <>
            <line className="unit-diameter" x1={q.x} y1={q.y} x2={minus.x} y2={minus.y} />
            <circle cx={minus.x} cy={minus.y} r={5.5} fill={UNIT_COLORS.negQ} />
            <text
              className="unit-point-label"
              data-testid="unit-point-negQ"
              x={minus.x + 8}
              y={minus.y + 14}
              fill={UNIT_COLORS.negQ}
            >
              −q
            </text>
          </>
        )}
        <circle cx={q.x} cy={q.y} r={5.5} fill={UNIT_COLORS.q} />
        <text className="unit-point-label" x={q.x + 8} y={q.y - 6} fill={UNIT_COLORS.q}>
          q
        </text>
      </svg>
      <figcaption>
        <p className="unit-figure-title">{t('unit.figure.title')}</p>
        <p className="mono" data-testid="figure-q0" data-value={d.q.w}>
          <Prose text={t('unit.figure.scalar', { r: formatNumber(v.ball.radius), q0 })} />
        </p>
        <p className="hint" data-testid="unit-text-otherSign">
          {t('unit.figure.choice', { other: formatNumber(-d.q.w) })}
        </p>
        {negate && (
          <p className="hint" data-testid="unit-text-negQ" style={{ color: UNIT_COLORS.negQ }}>
            {t('unit.figure.negate', { q0: formatNumber(d.negQ.w) })}
          </p>
        )}
      </figcaption>
    </figure>
  );
}
