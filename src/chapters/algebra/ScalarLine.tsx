import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { ALGEBRA_COLORS } from './colors';

const WIDTH = 320;
const HEIGHT = 46;
/** The line shows −2…2: |u₀v₀| ≤ 1 and |(u, v)| ≤ 1 for unit u and v. */
const REACH = 2;
const x = (value: number) => WIDTH / 2 + (value / REACH) * (WIDTH / 2 - 12);

/**
 * The scalar part of (5.2) on a number line: u₀v₀, then −(u, v) added head to tail, ending at
 * the scalar part of uv (the red dot).
 */
export function ScalarLine({
  u0v0,
  minusDot,
}: {
  readonly u0v0: number;
  readonly minusDot: number;
}) {
  const t = useT();
  const sum = u0v0 + minusDot;
  return (
    <svg
      className="algebra-scalar-line"
      viewBox={`0 0 ${WIDTH} ${HEIGHT}`}
      role="img"
      aria-label={t('algebra.scalarLine')}
    >
      <line x1={6} x2={WIDTH - 6} y1={30} y2={30} className="algebra-number-line" />
      {[-2, -1, 0, 1, 2].map((k) => (
        <g key={k}>
          <line x1={x(k)} x2={x(k)} y1={26} y2={34} className="algebra-number-line" />
          <text x={x(k)} y={45} textAnchor="middle" className="algebra-tick">
            {k < 0 ? `\u2212${-k}` : k}
          </text>
        </g>
      ))}
      <line x1={x(0)} x2={x(u0v0)} y1={16} y2={16} stroke={ALGEBRA_COLORS.u0v} strokeWidth={4} />
      <line
        x1={x(u0v0)}
        x2={x(sum)}
        y1={22}
        y2={22}
        stroke={ALGEBRA_COLORS.minusDot}
        strokeWidth={4}
      />
      <circle cx={x(sum)} cy={30} r={5} fill={PALETTE.product} />
    </svg>
  );
}
