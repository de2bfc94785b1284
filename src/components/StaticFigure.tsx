import { PALETTE } from '../scene/palette';
import { selectDerived } from '../state/derived';
import { useLiveState } from '../state/live';
import { type FlatPoint, type FlatSceneSpec, flatPicture } from './flatPicture';
import { useT } from './useT';
import './StaticFigure.css';

/** Half-width of the drawing, in units of space. */
const EXTENT = 2;
const HEAD = 0.12;

const COLOURS = { q: PALETTE.q, p: PALETTE.p, product: PALETTE.product } as const;

/** SVG y grows downwards. */
const px = (p: FlatPoint) => `${p.x.toFixed(4)},${(-p.y).toFixed(4)}`;

function ArrowHead({ tip, colour }: { readonly tip: FlatPoint; readonly colour: string }) {
  const length = Math.hypot(tip.x, tip.y);
  // Seen end-on the arrow is a point: a dot says where it is.
  if (length < HEAD) return <circle cx={tip.x} cy={-tip.y} r={0.05} fill={colour} />;
  const ux = tip.x / length;
  const uy = tip.y / length;
  const back = { x: tip.x - ux * HEAD, y: tip.y - uy * HEAD };
  const a = { x: back.x - uy * HEAD * 0.45, y: back.y + ux * HEAD * 0.45 };
  const b = { x: back.x + uy * HEAD * 0.45, y: back.y - ux * HEAD * 0.45 };
  return <polygon points={`${px(tip)} ${px(a)} ${px(b)}`} fill={colour} />;
}

/**
 * The chapter's 3D picture drawn flat in SVG, for a browser that cannot start WebGL: the
 * arrows as the starting camera sees them and the full path of the product's tip. It follows
 * every control, like the 3D scene.
 */
export function StaticFigure({
  spec,
  alt,
}: {
  /** What the chapter's scene shows, as its manifest declares it. */
  readonly spec: FlatSceneSpec;
  /** What the 3D scene would show, in words. */
  readonly alt: string;
}) {
  const t = useT();
  const s = useLiveState();
  const picture = flatPicture(spec, selectDerived(s));
  const missing = picture.arrows.filter((a) => !a.drawn).map((a) => a.name);
  return (
    <figure className="static-figure">
      <svg
        viewBox={`${-EXTENT} ${-EXTENT} ${2 * EXTENT} ${2 * EXTENT}`}
        role="img"
        aria-label={alt}
        data-testid="static-figure"
      >
        {picture.axes.map((axis) => (
          <g key={axis.name} stroke={PALETTE.axis} fill={PALETTE.axis}>
            <line x1={0} y1={0} x2={axis.tip.x} y2={-axis.tip.y} strokeWidth={0.012} />
            <text x={axis.tip.x * 1.08} y={-axis.tip.y * 1.08} fontSize={0.14} stroke="none">
              {axis.name}
            </text>
          </g>
        ))}
        {picture.traces.map((trace, i) => (
          <polygon
            // The traces of a chapter are fixed in number and order.
            // biome-ignore lint/suspicious/noArrayIndexKey: see above
            key={i}
            points={trace.map(px).join(' ')}
            fill="none"
            stroke={PALETTE.trace}
            strokeWidth={0.015}
            strokeDasharray="0.05 0.04"
            data-testid="static-trace"
          />
        ))}
        {picture.arrows
          .filter((a) => a.drawn)
          .map((a) => (
            <g key={a.role} data-testid={`static-arrow-${a.role}`}>
              <line
                x1={0}
                y1={0}
                x2={a.tip.x}
                y2={-a.tip.y}
                stroke={COLOURS[a.role]}
                strokeWidth={0.035}
              />
              <ArrowHead tip={a.tip} colour={COLOURS[a.role]} />
              <text
                x={a.tip.x + 0.08}
                y={-a.tip.y - 0.08}
                fontSize={0.18}
                fill={COLOURS[a.role]}
                fontStyle="italic"
              >
                {a.name}
              </text>
            </g>
          ))}
      </svg>
      <figcaption className="hint">
        {t('app.flatCaption')}
        {missing.length > 0 && ` ${t('app.flatMissing', { list: missing.join(', ') })}`}
      </figcaption>
    </figure>
  );
}
