import { formatAngle, formatNumber } from '../../components/format';
import { PlanePanel, type PlanePoint } from '../../components/PlanePanel';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { useStore } from '../../state/store';
import { ROTATION_COLORS } from './colors';
import {
  type SandwichPlane,
  STEP_PLANE_IDS,
  type StepPart,
  type StepPlaneId,
  sandwichPlanes,
} from './steps';

/** The active sandwich q p q⁻¹ = q (p q⁻¹). */
const ACTIVE = {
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
  figure: 'rotation.planes.figure',
  describe: 'rotation.planes.describe',
  halfAngle: 'rotation.planes.halfAngle',
  mid: { id: 'pqInv', label: 'rotation.label.pqInv', color: ROTATION_COLORS.pqInv },
  end: { id: 'qpqInv', label: 'rotation.label.qpqInv', color: ROTATION_COLORS.qpqInv },
} as const;

/** The passive sandwich q⁻¹ p q = (q⁻¹ p) q: q⁻¹ on the left first, then q on the right. */
const PASSIVE = {
  wz: {
    ...ACTIVE.wz,
    label: 'rotation.planes.passiveWzLabel',
    caption: 'rotation.planes.passiveWzCaption',
  },
  xy: {
    ...ACTIVE.xy,
    label: 'rotation.planes.passiveXyLabel',
    caption: 'rotation.planes.passiveXyCaption',
    none: 'rotation.planes.passiveXyNone',
    symbols: ['−φ', '−φ'],
  },
  figure: 'rotation.planes.passiveFigure',
  describe: 'rotation.planes.passiveDescribe',
  halfAngle: 'rotation.planes.passiveHalfAngle',
  mid: { id: 'qInvP', label: 'rotation.label.qInvP', color: ROTATION_COLORS.qInvP },
  end: { id: 'qInvPq', label: 'rotation.label.qInvPq', color: ROTATION_COLORS.qInvPq },
} as const;

/**
 * The step arcs: the first inner and coloured like the middle product, the second outer and
 * like the result, both inside the arrows (whose labels sit beyond their tips), as fractions
 * of the part's size.
 */
const ARCS = [
  { id: '1', share: 0.3 },
  { id: '2', share: 0.75 },
] as const;
/** The smallest arc radius, so that a short part keeps readable arcs. */
const MIN_ARC = 0.12;

/**
 * The two steps p → p q⁻¹ → q (p q⁻¹) on the (w, z) and (x, y) planes of q's frame, below the
 * 3D view: the half angle made visible. Each step turns each plane by φ; in (w, z) the turns
 * cancel, in (x, y) they add up to 2φ. In the passive sense the steps of q⁻¹ p q, which add up
 * to −2φ in (x, y). It follows a playing φ through the live state.
 */
export function StepsFigure() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const sense = useStore((s) => s.sense);
  const spec = sense === 'passive' ? PASSIVE : ACTIVE;
  const view = sandwichPlanes(d, sense);
  const names = {
    p: t('object.p'),
    mid: t(spec.mid.label),
    end: t(spec.end.label),
  };
  const colors = [spec.mid.color, spec.end.color] as const;
  const at = (part: StepPart) =>
    part.angle === null
      ? t('rotation.planes.atOrigin')
      : t('rotation.planes.pointAt', {
          angle: formatAngle(part.angle),
          radius: formatNumber(part.radius, 3),
        });

  const points = (plane: SandwichPlane): PlanePoint[] => [
    // Where the result is back on p (always in (w, z)), one label names both.
    {
      id: spec.end.id,
      label: plane.backOnP ? '' : names.end,
      color: spec.end.color,
      value: plane.end.value,
    },
    { id: spec.mid.id, label: names.mid, color: spec.mid.color, value: plane.mid.value },
    {
      id: 'p',
      label: plane.backOnP ? `${names.p} = ${names.end}` : names.p,
      color: PALETTE.p,
      value: plane.p.value,
    },
  ];

  const panel = (id: StepPlaneId) => {
    const plane = view[id];
    const panelSpec = spec[id];
    const { one, two } = plane;
    const turned = one !== null && two !== null && plane.p.angle !== null;
    const starts = [plane.p.angle, plane.mid.angle];
    return (
      <PlanePanel
        key={id}
        testId={`steps-${id}`}
        title={t(panelSpec.title)}
        axes={panelSpec.axes}
        label={t(panelSpec.label)}
        description={t(spec.describe, {
          p: at(plane.p),
          pqInv: at(plane.mid),
          qpqInv: at(plane.end),
          mid: at(plane.mid),
          end: at(plane.end),
        })}
        caption={
          turned
            ? t(panelSpec.caption, {
                one: formatAngle(one),
                two: formatAngle(two),
                sum: formatAngle(one + two),
              })
            : t(panelSpec.none)
        }
        points={points(plane)}
        turns={
          turned
            ? ARCS.map((arc, k) => {
                const radius = Math.max(MIN_ARC * (2 * k + 1), arc.share * plane.p.radius);
                return {
                  id: arc.id,
                  color: colors[k] ?? spec.end.color,
                  radius,
                  from: starts[k] ?? 0,
                  by: k === 0 ? one : two,
                  label: panelSpec.symbols[k] ?? '',
                };
              })
            : []
        }
      />
    );
  };

  return (
    <figure className="rotation-steps-figure" aria-label={t(spec.figure)}>
      <div className="rotation-steps-panels">{STEP_PLANE_IDS.map(panel)}</div>
      <figcaption className="rotation-steps-caption">{t(spec.halfAngle)}</figcaption>
    </figure>
  );
}
