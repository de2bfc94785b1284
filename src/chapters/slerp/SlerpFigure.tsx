import { formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { radToDeg } from '../../quaternion';
import { useLiveState } from '../../state/live';
import { SLERP_COLORS } from './colors';
import { SPEED_SAMPLES, slerpModel, slerpNow, timeOf } from './model';
import type { SlerpMethod } from './state';
import { useSlerp } from './state';

const W = 300;
const H = 170;
const LEFT = 44;
const RIGHT = 18;
const TOP = 12;
const BOTTOM = 22;
const PLOTTED: readonly { m: SlerpMethod; dash?: string }[] = [
  { m: 'euler', dash: '2 3' },
  { m: 'nlerp', dash: '7 4' },
  { m: 'short' },
];

/** A round top for the speed axis, in degrees per unit t: 1, 2 or 5 times a power of ten. */
function niceTop(max: number): number {
  if (!(max > 1)) return 10;
  const p = 10 ** Math.floor(Math.log10(max));
  for (const k of [1, 2, 2.5, 5, 10]) if (k * p >= max) return k * p;
  return 10 * p;
}

const x = (t: number) => LEFT + t * (W - LEFT - RIGHT);

/**
 * The angular speed over t of slerp (flat), nlerp and the Euler blend, in degrees per unit of
 * t, with the current t marked; the long way's constant speed is named below. Every number is
 * the core's (quaternion/interpolation.ts, angularSpeed).
 */
export function SlerpFigure() {
  const t = useT();
  const slice = useSlerp((s) => s);
  const time = useLiveState((s) => timeOf(s.phi));
  const model = slerpModel(slice);
  const now = slerpNow(model, time);
  const top = niceTop(radToDeg(Math.max(...PLOTTED.map(({ m }) => model.speedRange[m][1]))) * 1.05);
  const y = (rad: number) => TOP + (1 - radToDeg(rad) / top) * (H - TOP - BOTTOM);
  const line = (m: SlerpMethod) =>
    model.speeds[m]
      .map((v, k) => `${k === 0 ? 'M' : 'L'} ${x(k / SPEED_SAMPLES).toFixed(1)} ${y(v).toFixed(1)}`)
      .join(' ');
  const deg = (rad: number) => formatNumber(radToDeg(rad), 1);
  const range = (m: SlerpMethod) => {
    const [lo, hi] = model.speedRange[m];
    return { min: deg(lo), max: deg(hi) };
  };
  const kind = model.way.kind;
  return (
    <figure className="slerp-figure">
      <svg
        viewBox={`0 0 ${W} ${H}`}
        width={W}
        height={H}
        role="img"
        aria-label={t('slerp.plot.alt', {
          short: deg(model.way.shortTurn),
          nlerpMin: range('nlerp').min,
          nlerpMax: range('nlerp').max,
          eulerMin: range('euler').min,
          eulerMax: range('euler').max,
        })}
      >
        <line className="slerp-plot-axis" x1={LEFT} y1={y(0)} x2={W - RIGHT} y2={y(0)} />
        <line className="slerp-plot-axis" x1={LEFT} y1={TOP} x2={LEFT} y2={y(0)} />
        {[0, top / 2, top].map((v) => (
          <text
            key={v}
            className="slerp-plot-tick"
            x={LEFT - 5}
            y={y((v * Math.PI) / 180) + 4}
            textAnchor="end"
          >
            {formatNumber(v, 0)}°
          </text>
        ))}
        {[0, 0.5, 1].map((v) => (
          <text key={v} className="slerp-plot-tick" x={x(v)} y={y(0) + 15} textAnchor="middle">
            {formatNumber(v, 1)}
          </text>
        ))}
        <text className="slerp-plot-tick" x={W - RIGHT + 6} y={y(0) + 4}>
          t
        </text>
        {PLOTTED.map(({ m, dash }) => (
          <path
            key={m}
            className="slerp-plot-line"
            d={line(m)}
            stroke={SLERP_COLORS[m]}
            strokeDasharray={dash}
          />
        ))}
        <line className="slerp-plot-now" x1={x(time)} y1={TOP} x2={x(time)} y2={y(0)} />
      </svg>
      <figcaption>
        <p className="slerp-figure-title">{t('slerp.plot.title')}</p>
        <ul className="slerp-legend">
          <li data-testid="speed-short" data-value={now.speedAt.short}>
            <span className="slerp-key solid" style={{ borderColor: SLERP_COLORS.short }} />
            {t('slerp.plot.short', { value: deg(now.speedAt.short) })}
          </li>
          <li data-testid="speed-nlerp" data-value={now.speedAt.nlerp}>
            <span className="slerp-key dashed" style={{ borderColor: SLERP_COLORS.nlerp }} />
            {t('slerp.plot.nlerp', { value: deg(now.speedAt.nlerp), ...range('nlerp') })}
          </li>
          <li data-testid="speed-euler" data-value={now.speedAt.euler}>
            <span className="slerp-key dotted" style={{ borderColor: SLERP_COLORS.euler }} />
            {t('slerp.plot.euler', { value: deg(now.speedAt.euler), ...range('euler') })}
          </li>
          <li data-testid="speed-long" data-value={now.speedAt.long}>
            <span className="slerp-key faint" style={{ borderColor: SLERP_COLORS.long }} />
            {t('slerp.plot.long', { value: deg(now.speedAt.long) })}
          </li>
        </ul>
        {kind !== 'general' && (
          <p className="slerp-plain" role="status" data-testid="slerp-degenerate">
            <Prose
              text={t(kind === 'same' ? 'slerp.degenerate.same' : 'slerp.degenerate.opposite')}
            />
          </p>
        )}
      </figcaption>
    </figure>
  );
}
