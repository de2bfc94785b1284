import { formatAngle, formatNumber } from '../../components/format';
import { PlanePanel } from '../../components/PlanePanel';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { PLANE_IDS, type PlaneId, type PlanePart, planesView } from './model';
import { usePlaneCurves } from './usePlaneCurves';

export const FRAME_NAMES = {
  world: 'planes.frameWorld',
  q: 'planes.frameQ',
  p: 'planes.frameP',
} as const;

const SPEC = {
  wz: { title: 'planes.wzTitle', label: 'planes.wzLabel', axes: ['w', 'z'] },
  xy: { title: 'planes.xyTitle', label: 'planes.xyLabel', axes: ['x', 'y'] },
} as const;

/**
 * The (w, z) and (x, y) planes of q, p and qp in the chosen frame, side by side below the 3D
 * view: the same state and the same colours. The trace grows as φ plays, like the 3D trace.
 */
export function PlanesFigure() {
  const t = useT();
  const s = useLiveState();
  const d = selectDerived(s);
  const view = planesView(d, s);
  const curves = usePlaneCurves(d, s, view.rotation);
  const frameName = t(FRAME_NAMES[s.frame]);
  const at = (part: PlanePart) =>
    part.angle === null
      ? t('planes.atOrigin')
      : t('planes.pointAt', {
          angle: formatAngle(part.angle),
          radius: formatNumber(part.radius, 3),
        });

  const panel = (plane: PlaneId) => {
    const parts = view.parts[plane];
    const by = view.turn[plane];
    const turnText = by === null ? t('planes.noAngle') : formatAngle(by);
    return (
      <PlanePanel
        key={plane}
        testId={`plane-${plane}`}
        title={t(SPEC[plane].title)}
        axes={SPEC[plane].axes}
        label={t(SPEC[plane].label, { frame: frameName })}
        description={t('planes.describe', {
          q: at(parts.q),
          p: at(parts.p),
          qp: at(parts.qp),
          turn: turnText,
        })}
        caption={
          by === null
            ? t('planes.turnNone')
            : t('planes.turnCaption', { turn: turnText, phi: formatAngle(s.phi) })
        }
        points={[
          { id: 'q', label: t('object.q'), color: PALETTE.q, value: parts.q.value },
          { id: 'p', label: t('object.p'), color: PALETTE.p, value: parts.p.value },
          { id: 'qp', label: t('object.qp'), color: PALETTE.product, value: parts.qp.value },
        ]}
        trace={s.show.trace ? curves.trace[plane] : { ...curves.trace[plane], count: 0 }}
        path={s.show.path ? curves.path[plane] : null}
        turns={
          by === null || parts.p.angle === null
            ? []
            : [{ id: 'qp', from: parts.p.angle, by, label: `Δ ${turnText}` }]
        }
      />
    );
  };

  return (
    <figure className="planes-figure" aria-label={t('planes.figure', { frame: frameName })}>
      {PLANE_IDS.map(panel)}
    </figure>
  );
}
