import { formatNumber } from '../../components/format';
import { gridStep, type PlaneFrame } from './planeGeometry';

/** How far right of the imaginary axis its name reaches, in px (the name starts 8 px off it). */
const IM_NAME_REACH = 30;

/**
 * The grid, the axes with their numbers, and the unit circle: the still part of the plane.
 * `keepClear` is the corner that the zoom buttons cover (their row's left edge and bottom): the
 * imaginary axis's name goes below it when the axis runs under it, as on a phone.
 */
export function PlaneGrid({
  frame,
  keepClear = null,
}: {
  readonly frame: PlaneFrame;
  readonly keepClear?: { readonly left: number; readonly bottom: number } | null;
}) {
  const { width, height, cx, cy, scale } = frame;
  const imY = keepClear && cx + IM_NAME_REACH > keepClear.left ? keepClear.bottom + 14 : 14;
  const step = gridStep(frame.extent);
  const reach = Math.ceil(Math.max(width, height) / 2 / scale);
  const lines: number[] = [];
  for (let k = -reach; k <= reach; k += step / 2) if (k !== 0) lines.push(k);
  const major = (k: number) => Math.abs(k / step - Math.round(k / step)) < 1e-9;
  return (
    // biome-ignore lint/a11y/noAriaHiddenOnFocusable: an SVG group is not focusable; the grid is decoration.
    <g aria-hidden="true">
      {lines.map((k) => (
        <g key={k} className={major(k) ? 'complex-grid-major' : 'complex-grid'}>
          <line x1={cx + k * scale} x2={cx + k * scale} y1={0} y2={height} />
          <line y1={cy - k * scale} y2={cy - k * scale} x1={0} x2={width} />
        </g>
      ))}
      <line className="complex-axis" x1={0} x2={width} y1={cy} y2={cy} />
      <line className="complex-axis" y1={0} y2={height} x1={cx} x2={cx} />
      {lines.filter(major).map((k) => (
        <g key={`t${k}`} className="complex-tick">
          <text x={cx + k * scale} y={cy + 16} textAnchor="middle">
            {formatNumber(k, 0)}
          </text>
          <text x={cx - 6} y={cy - k * scale + 4} textAnchor="end">
            {k === 1 ? 'i' : k === -1 ? '\u2212i' : `${formatNumber(k, 0)}i`}
          </text>
        </g>
      ))}
      <text className="complex-axis-name" x={width - 8} y={cy - 8} textAnchor="end">
        Re
      </text>
      <text className="complex-axis-name" x={cx + 8} y={imY}>
        Im
      </text>
      <circle className="complex-unit-circle" cx={cx} cy={cy} r={scale} />
    </g>
  );
}
