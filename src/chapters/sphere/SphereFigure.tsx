import { useRef } from 'react';
import { formatAngle, formatNumber } from '../../components/format';
import { PlanePanel } from '../../components/PlanePanel';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import {
  PLANE_IDS,
  PLANE_PATH_LENGTH,
  PLANE_PATH_SAMPLES,
  type PlaneId,
  type PlanePart,
  planePathInto,
  spherePlanes,
} from './planes';
import { fieldOf } from './state';

const SPEC = {
  wz: { title: 'sphere.plane.wzTitle', axes: ['w', 'z'] },
  xy: { title: 'sphere.plane.xyTitle', axes: ['x', 'y'] },
} as const;

/**
 * Beside the 3-sphere, the same turn in the (w, z) and (x, y) planes of q's frame: left
 * multiplication by q turns both by φ, one rigid turn of ℝ⁴ (the panels of the 2+2 chapter).
 * With the right fibres shown, the panels show pq, which turns (x, y) by −φ.
 */
export function SphereFigure() {
  const t = useT();
  const s = useLiveState();
  const d = selectDerived(s);
  const { side } = fieldOf(s);
  const planes = spherePlanes(d, side);
  const buffer = useRef<Float64Array | null>(null);
  buffer.current ??= new Float64Array(PLANE_PATH_LENGTH);
  const path = planePathInto(buffer.current, d, side);
  const product = side === 'left' ? t('object.qp') : t('object.pq');
  const at = (part: PlanePart) =>
    part.angle === null
      ? t('sphere.plane.atOrigin')
      : t('sphere.plane.pointAt', {
          angle: formatAngle(part.angle),
          radius: formatNumber(part.radius, 3),
        });

  const panel = (plane: PlaneId) => {
    const parts = planes.parts[plane];
    const by = planes.turn[plane];
    const turnText = by === null ? '' : formatAngle(by);
    return (
      <PlanePanel
        key={plane}
        testId={`sphere-plane-${plane}`}
        title={t(SPEC[plane].title)}
        axes={SPEC[plane].axes}
        label={t('sphere.plane.label', { plane: t(SPEC[plane].title) })}
        description={t('sphere.plane.describe', {
          q: at(parts.q),
          p: at(parts.p),
          qp: at(parts.qp),
          product,
        })}
        caption={
          by === null
            ? t('sphere.plane.turnNone')
            : t('sphere.plane.turnCaption', { turn: turnText, phi: formatAngle(s.phi), product })
        }
        points={[
          { id: 'q', label: t('object.q'), color: PALETTE.q, value: parts.q.value },
          { id: 'p', label: t('object.p'), color: PALETTE.p, value: parts.p.value },
          { id: 'qp', label: product, color: PALETTE.product, value: parts.qp.value },
        ]}
        path={{ buffer: path, offset: plane === 'wz' ? 0 : 2, count: PLANE_PATH_SAMPLES }}
        turns={
          by === null || parts.p.angle === null
            ? []
            : [{ id: 'qp', from: parts.p.angle, by, label: `Δ ${turnText}` }]
        }
      />
    );
  };

  return (
    <figure className="sphere-planes" aria-label={t('sphere.plane.figure')}>
      {PLANE_IDS.map(panel)}
    </figure>
  );
}
