import { useCallback, useId, useLayoutEffect, useRef, useState } from 'react';
import { formatAngle, formatNumber } from '../../components/format';
import { useT } from '../../components/useT';
import type { Complex } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { useStore } from '../../state/store';
import { formatComplex } from './formulas';
import { MovablePoint } from './MovablePoint';
import { clampModulus, complexPicture, EXTENTS } from './model';
import { PlaneDrawing } from './PlaneDrawing';
import { PlaneGrid } from './PlaneGrid';
import { fromPx, insideView, planeFrame, toPx } from './planeGeometry';
import { complexState, MAX_MODULUS, setComplex, setComplexView } from './state';

/** Follows the size of an element; measured before the first paint, then on every resize. */
function useSize() {
  const ref = useRef<HTMLDivElement>(null);
  const [size, setSize] = useState({ width: 0, height: 0 });
  useLayoutEffect(() => {
    const el = ref.current;
    if (!el) return;
    const measure = () => {
      const r = el.getBoundingClientRect();
      setSize((s) =>
        s.width === r.width && s.height === r.height ? s : { width: r.width, height: r.height },
      );
    };
    measure();
    const observer = new ResizeObserver(measure);
    observer.observe(el);
    return () => observer.disconnect();
  }, []);
  return { ref, ...size };
}

/**
 * Where the zoom buttons' row sits over the plane: its left edge and its bottom, in px from the
 * plane's top-left corner (null before it is measured), so that no axis name goes under it.
 */
function useRowOver(plane: React.RefObject<HTMLDivElement | null>) {
  const row = useRef<HTMLDivElement>(null);
  const [box, setBox] = useState<{ left: number; bottom: number } | null>(null);
  useLayoutEffect(() => {
    const over = plane.current;
    const el = row.current;
    if (!over || !el) return;
    const measure = () => {
      const p = over.getBoundingClientRect();
      const r = el.getBoundingClientRect();
      const left = r.left - p.left;
      const bottom = r.bottom - p.top;
      setBox((b) => (b && b.left === left && b.bottom === bottom ? b : { left, bottom }));
    };
    measure();
    const observer = new ResizeObserver(measure);
    observer.observe(over);
    observer.observe(el);
    return () => observer.disconnect();
  }, [plane]);
  return { row, box };
}

/** The complex plane of §2: two movable factors, their product, arcs, conjugates. */
export function ComplexPlane() {
  const t = useT();
  const helpId = useId();
  const z1 = complexState.use((s) => s.z1);
  const z2 = complexState.use((s) => s.z2);
  const view = complexState.use((s) => s);
  const locked = useStore((s) => s.locked);
  const picture = complexPicture(z1, z2);
  const { ref, width, height } = useSize();
  const { row, box: rowBox } = useRowOver(ref);
  const svg = useRef<SVGSVGElement>(null);
  const frame = planeFrame(width, height, EXTENTS[view.zoom] ?? 2.5);

  const fromClient = useCallback(
    (clientX: number, clientY: number): Complex | null => {
      const ctm = svg.current?.getScreenCTM();
      if (!ctm) return null;
      const p = new DOMPoint(clientX, clientY).matrixTransform(ctm.inverse());
      return fromPx(frame, p.x, p.y);
    },
    [frame],
  );

  const points = [
    { id: 'z1', name: 'z₁', z: z1, r: picture.r1, phi: picture.phi1, color: PALETTE.q },
    { id: 'z2', name: 'z₂', z: z2, r: picture.r2, phi: picture.phi2, color: PALETTE.p },
  ] as const;
  const outside = [
    ...points.filter((p) => !insideView(frame, p.z)).map((p) => ({ name: p.name, r: p.r })),
    ...(insideView(frame, picture.product) ? [] : [{ name: 'z₁z₂', r: picture.rProduct }]),
  ];

  return (
    <div className="complex-figure" data-testid="complex-figure">
      <div ref={ref} className="complex-plane">
        {width > 0 && (
          // biome-ignore lint/a11y/useSemanticElements: an SVG cannot be a fieldset; it groups the two points.
          <svg
            ref={svg}
            width={width}
            height={height}
            viewBox={`0 0 ${width} ${height}`}
            role="group"
            aria-label={t('chapter.complex.alt')}
          >
            <PlaneGrid frame={frame} keepClear={rowBox} />
            <PlaneDrawing
              frame={frame}
              picture={picture}
              showConjugates={view.conjugates}
              showEuler={view.euler}
            />
            {points.map((p) => {
              const at = toPx(frame, p.z);
              return (
                <MovablePoint
                  key={p.id}
                  value={p.z}
                  x={at.x}
                  y={at.y}
                  color={p.color}
                  label={t('complex.point', { name: p.name })}
                  roleDescription={t('complex.pointRole')}
                  valueText={t('complex.pointValue', {
                    name: p.name,
                    value: formatComplex(p.z, 2),
                    r: formatNumber(p.r, 2),
                    phi: formatAngle(p.phi),
                  })}
                  modulus={p.r}
                  maxModulus={MAX_MODULUS}
                  describedBy={helpId}
                  fromClient={fromClient}
                  onMove={(z) => setComplex(p.id, clampModulus(z))}
                  disabled={locked}
                />
              );
            })}
          </svg>
        )}
      </div>
      <p id={helpId} className="hint complex-help">
        {t('complex.pointHelp', { max: MAX_MODULUS })}
      </p>
      <div className="complex-overlay">
        <div ref={row} className="button-row">
          <button
            type="button"
            onClick={() => setComplexView({ zoom: view.zoom - 1 })}
            disabled={locked || view.zoom === 0}
          >
            {t('complex.zoomIn')}
          </button>
          <button
            type="button"
            onClick={() => setComplexView({ zoom: view.zoom + 1 })}
            disabled={locked || view.zoom === EXTENTS.length - 1}
          >
            {t('complex.zoomOut')}
          </button>
        </div>
        {outside.map((o) => (
          <p key={o.name} className="complex-outside">
            {t('complex.outside', { name: o.name, r: formatNumber(o.r, 2) })}
          </p>
        ))}
      </div>
    </div>
  );
}
