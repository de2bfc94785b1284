import type { Complex } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import type { ComplexPicture } from './model';
import { arcLabelAt, arcPath, arcRadius, insideView, type PlaneFrame, toPx } from './planeGeometry';

/** Arc radii as fractions of the unit: φ₁ inside, φ₂ next, the sum φ₁ + φ₂ outermost. */
const ARC_RADII = [0.3, 0.45, 0.62] as const;
const ZERO = 1e-9;

interface PlaneDrawingProps {
  readonly frame: PlaneFrame;
  readonly picture: ComplexPicture;
  readonly showConjugates: boolean;
  readonly showEuler: boolean;
}

function Vector({ frame, z, color }: { frame: PlaneFrame; z: Complex; color: string }) {
  const { x, y } = toPx(frame, z);
  return (
    <line className="complex-vector" x1={frame.cx} y1={frame.cy} x2={x} y2={y} stroke={color} />
  );
}

function Arc(props: {
  frame: PlaneFrame;
  radius: number;
  to: number;
  from?: number;
  color: string;
  label: string;
}) {
  const { frame, radius, to, from = 0, color, label } = props;
  const d = arcPath(frame, radius, from, to);
  if (!d) return null;
  const at = arcLabelAt(frame, radius + 14, from, to);
  return (
    <g className="complex-arc">
      <path d={d} stroke={color} />
      <text x={at.x} y={at.y + 4} fill={color} textAnchor="middle">
        {label}
      </text>
    </g>
  );
}

function Label({
  frame,
  z,
  text,
  color,
}: {
  frame: PlaneFrame;
  z: Complex;
  text: string;
  color: string;
}) {
  const { x, y } = toPx(frame, z);
  // Put the label on the side away from the origin, so it does not cover the vectors.
  const right = z.re >= 0;
  return (
    <text
      className="complex-label"
      x={x + (right ? 15 : -15)}
      y={y + (z.im >= 0 ? -12 : 22)}
      fill={color}
      textAnchor={right ? 'start' : 'end'}
    >
      {text}
    </text>
  );
}

/** Where a point outside the view meets the edge, for an arrow that points at it. */
function edgeMarker(frame: PlaneFrame, z: Complex) {
  const { x, y } = toPx(frame, z);
  const dx = x - frame.cx;
  const dy = y - frame.cy;
  const t = Math.min(
    (frame.width / 2 - 14) / Math.abs(dx || 1e-9),
    (frame.height / 2 - 14) / Math.abs(dy || 1e-9),
  );
  return {
    x: frame.cx + dx * t,
    y: frame.cy + dy * t,
    angle: (Math.atan2(dy, dx) * 180) / Math.PI,
  };
}

/** The moving part of the plane: vectors, angle arcs, conjugates, e^{iφ₁} and the product. */
export function PlaneDrawing({ frame, picture: c, showConjugates, showEuler }: PlaneDrawingProps) {
  const productInside = insideView(frame, c.product);
  const marker = productInside ? null : edgeMarker(frame, c.product);
  const unit1 = { re: Math.cos(c.phi1), im: Math.sin(c.phi1) };
  const u = toPx(frame, unit1);
  const at = toPx(frame, c.product);
  return (
    // biome-ignore lint/a11y/noAriaHiddenOnFocusable: an SVG group is not focusable; the readouts say all this in words.
    <g aria-hidden="true">
      {c.r1 > ZERO && (
        <Arc
          frame={frame}
          radius={arcRadius(frame, ARC_RADII[0])}
          to={c.phi1}
          color={PALETTE.q}
          label="φ₁"
        />
      )}
      {c.r2 > ZERO && (
        <Arc
          frame={frame}
          radius={arcRadius(frame, ARC_RADII[1])}
          to={c.phi2}
          color={PALETTE.p}
          label="φ₂"
        />
      )}
      {c.r1 > ZERO && c.r2 > ZERO && (
        <Arc
          frame={frame}
          radius={arcRadius(frame, ARC_RADII[2])}
          to={c.phiSum}
          color={PALETTE.product}
          label="φ₁+φ₂"
        />
      )}
      {showEuler && c.r1 > ZERO && (
        <g className="complex-euler">
          <line x1={u.x} y1={u.y} x2={u.x} y2={frame.cy} />
          <line x1={u.x} y1={u.y} x2={frame.cx} y2={u.y} />
          <circle cx={u.x} cy={u.y} r={3.5} />
          <text
            x={u.x + (unit1.re >= 0 ? 8 : -8)}
            y={u.y + (unit1.im >= 0 ? 16 : -8)}
            textAnchor={unit1.re >= 0 ? 'start' : 'end'}
          >
            e
            <tspan dy={-6} fontSize="0.75em">
              iφ₁
            </tspan>
          </text>
        </g>
      )}
      {showConjugates &&
        (
          [
            [c.z1, c.conj1, PALETTE.q, 'z̄₁'],
            [c.z2, c.conj2, PALETTE.p, 'z̄₂'],
          ] as const
        ).map(([z, zBar, color, name]) => {
          const a = toPx(frame, z);
          const b = toPx(frame, zBar);
          return (
            <g key={name} className="complex-conjugate">
              <line x1={a.x} y1={a.y} x2={b.x} y2={b.y} stroke={color} />
              <circle cx={b.x} cy={b.y} r={5} stroke={color} />
              <Label frame={frame} z={zBar} text={name} color={color} />
            </g>
          );
        })}
      <Vector frame={frame} z={c.z1} color={PALETTE.q} />
      <Vector frame={frame} z={c.z2} color={PALETTE.p} />
      {productInside ? (
        <g>
          <Vector frame={frame} z={c.product} color={PALETTE.product} />
          <circle cx={at.x} cy={at.y} r={6} fill={PALETTE.product} />
          <Label frame={frame} z={c.product} text="z₁z₂" color={PALETTE.product} />
        </g>
      ) : (
        marker && (
          <g
            transform={`translate(${marker.x} ${marker.y}) rotate(${marker.angle})`}
            className="complex-edge"
          >
            <path d="M -10 -7 L 4 0 L -10 7 Z" fill={PALETTE.product} />
            <text
              x={-14}
              y={-10}
              fill={PALETTE.product}
              textAnchor="end"
              transform={`rotate(${-marker.angle} -14 -10)`}
            >
              z₁z₂
            </text>
          </g>
        )
      )}
      <Label frame={frame} z={c.z1} text="z₁" color={PALETTE.q} />
      <Label frame={frame} z={c.z2} text="z₂" color={PALETTE.p} />
    </g>
  );
}
