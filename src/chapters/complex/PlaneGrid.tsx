import { formatNumber } from '../../components/format';
import { gridStep, type PlaneFrame } from './planeGeometry';

/** The grid, the axes with their numbers, and the unit circle: the still part of the plane. */
export function PlaneGrid({ frame }: { readonly frame: PlaneFrame }) {
  const { width, height, cx, cy, scale } = frame;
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
      <text className="complex-axis-name" x={cx + 8} y={14}>
        Im
      </text>
      <circle className="complex-unit-circle" cx={cx} cy={cy} r={scale} />
    </g>
  );
}
