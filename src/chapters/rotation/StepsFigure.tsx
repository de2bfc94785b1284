import { formatAngle, formatNumber } from '../../components/format';
import { PlanePanel, type PlanePoint } from '../../components/PlanePanel';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { ROTATION_COLORS } from './colors';
import {
  STEP_PLANE_IDS,
  type StepPart,
  type StepPlane,
  type StepPlaneId,
  twoStepPlanes,
} from './steps';

const SPEC = {
  wz: {
    title: 'rotation.planes.wzTitle',
    label: 'rotation.planes.wzLabel',
    caption: 'rotation.planes.wzCaption',
    none: 'rotation.planes.wzNone',
    axes: ['w', 'z'],
    // The symbols of the two turns, as (6.25)–(6.26) name them.
    symbols: ['−φ', '+φ'],
  },
  xy: {
    title: 'rotation.planes.xyTitle',
    label: 'rotation.planes.xyLabel',
    caption: 'rotation.planes.xyCaption',
    none: 'rotation.planes.xyNone',
    axes: ['x', 'y'],
    symbols: ['+φ', '+φ'],
  },
} as const;

/**
 * The step arcs: the first inner and orange like p q⁻¹, the second outer and red like q p q⁻¹,
 * both inside the arrows (whose labels sit beyond their tips), as fractions of the part's size.
 */
const ARCS = [
  { id: '1', color: ROTATION_COLORS.pqInv, share: 0.3 },
  { id: '2', color: ROTATION_COLORS.qpqInv, share: 0.75 },
] as const;
/** The smallest arc radius, so that a short part keeps readable arcs. */
const MIN_ARC = 0.12;

/**
 * The two steps p → p q⁻¹ → q (p q⁻¹) on the (w, z) and (x, y) planes of q's frame, below the
 * 3D view: the half angle made visible. Each step turns each plane by φ; in (w, z) the turns
 * cancel, in (x, y) they add up to 2φ. It follows a playing φ through the live state.
 */
export function StepsFigure() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const view = twoStepPlanes(d);
  const names = {
    p: t('object.p'),
    pqInv: t('rotation.label.pqInv'),
    qpqInv: t('rotation.label.qpqInv'),
  };
  const at = (part: StepPart) =>
    part.angle === null
      ? t('rotation.planes.atOrigin')
      : t('rotation.planes.pointAt', {
          angle: formatAngle(part.angle),
          radius: formatNumber(part.radius, 3),
        });

  const points = (plane: StepPlane): PlanePoint[] => [
    // Where q p q⁻¹ is back on p (always in (w, z)), one label names both.
    {
      id: 'qpqInv',
      label: plane.backOnP ? '' : names.qpqInv,
      color: ROTATION_COLORS.qpqInv,
      value: plane.qpqInv.value,
    },
    { id: 'pqInv', label: names.pqInv, color: ROTATION_COLORS.pqInv, value: plane.pqInv.value },
    {
      id: 'p',
      label: plane.backOnP ? `${names.p} = ${names.qpqInv}` : names.p,
      color: PALETTE.p,
      value: plane.p.value,
    },
  ];

  const panel = (id: StepPlaneId) => {
    const plane = view[id];
    const spec = SPEC[id];
    const { one, two } = plane;
    const turned = one !== null && two !== null && plane.p.angle !== null;
    const starts = [plane.p.angle, plane.pqInv.angle];
    return (
      <PlanePanel
        key={id}
        testId={`steps-${id}`}
        title={t(spec.title)}
        axes={spec.axes}
        label={t(spec.label)}
        description={t('rotation.planes.describe', {
          p: at(plane.p),
          pqInv: at(plane.pqInv),
          qpqInv: at(plane.qpqInv),
        })}
        caption={
          turned
            ? t(spec.caption, {
                one: formatAngle(one),
                two: formatAngle(two),
                sum: formatAngle(one + two),
              })
            : t(spec.none)
        }
        points={points(plane)}
        turns={
          turned
            ? ARCS.map((arc, k) => {
                const radius = Math.max(MIN_ARC * (2 * k + 1), arc.share * plane.p.radius);
                return {
                  id: arc.id,
                  color: arc.color,
                  radius,
                  from: starts[k] ?? 0,
                  by: k === 0 ? one : two,
                  label: spec.symbols[k] ?? '',
                };
              })
            : []
        }
      />
    );
  };

  return (
    <figure className="rotation-steps-figure" aria-label={t('rotation.planes.figure')}>
      <div className="rotation-steps-panels">{STEP_PLANE_IDS.map(panel)}</div>
      <figcaption className="rotation-steps-caption">{t('rotation.planes.halfAngle')}</figcaption>
    </figure>
  );
}
