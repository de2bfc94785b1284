import { useT } from '../../components/useT';
import { vec3 } from '../../quaternion';
import { AxisLine } from '../../scene/AxisLine';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { ProjectedPoint } from '../../scene/ProjectedPoint';
import { PALETTE } from '../../scene/palette';
import { FADE_RADIUS } from '../../scene/stereographicView';
import { UnitSphere } from '../../scene/UnitSphere';
import { useStore } from '../../state/store';
import { FIELD_COLORS } from './colors';
import { FibreLine } from './FibreLine';
import { fieldView, MAX_FIELD, sphereView } from './model';
import { fieldOf } from './state';

const ORIGIN = vec3(0, 0, 0);
const FIELD_SLOTS = Array.from({ length: MAX_FIELD }, (_, j) => j);

/**
 * S³ projected from −1: 1 at the origin, the pure unit quaternions on the faint unit sphere, q
 * on its line along n, p's Hopf fibre (the circle on which qp runs as φ plays), and the field of
 * fibres. Every curve is drawn bright near the origin and faint further out, and clipped where
 * it runs off towards −1.
 */
export function SphereScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  return (
    <group>
      <CoordinateAxes visible={show.axes} />
      <UnitSphere visible={show.sphere} />
      <AxisLine
        color={PALETTE.q}
        label={t('sphere.label.qLine')}
        visible={show.path}
        pick={(d) => ({ axis: d.n, halfLength: FADE_RADIUS, emphasis: false })}
      />
      {FIELD_SLOTS.map((j) => {
        const color = FIELD_COLORS[j % FIELD_COLORS.length] ?? PALETTE.path;
        const fibre = (d: Parameters<typeof sphereView>[0], s: Parameters<typeof fieldOf>[0]) => {
          const { count, side } = fieldOf(s);
          return fieldView(d, side, count).fibres[j] ?? null;
        };
        return [
          <FibreLine
            key={`faint-${j}`}
            color={color}
            width={1}
            opacity={0.35}
            under
            pick={(d, s) => fibre(d, s)?.faint ?? null}
          />,
          <FibreLine
            key={`bright-${j}`}
            color={color}
            width={1.6}
            opacity={0.8}
            pick={(d, s) => fibre(d, s)?.bright ?? null}
          />,
        ];
      })}
      <FibreLine
        color={PALETTE.trace}
        width={1.5}
        opacity={0.4}
        under
        pick={(d) => sphereView(d).orbit.faint}
      />
      <FibreLine color={PALETTE.trace} width={2.5} pick={(d) => sphereView(d).orbit.bright} />
      <ProjectedPoint color={PALETTE.axis} label="1" radius={0.045} pick={() => ORIGIN} />
      <ProjectedPoint color={PALETTE.q} label={t('object.q')} pick={(d) => sphereView(d).q} />
      <ProjectedPoint color={PALETTE.p} label={t('object.p')} pick={(d) => sphereView(d).p} />
      <ProjectedPoint
        color={PALETTE.product}
        label={t('object.qp')}
        pick={(d) => sphereView(d).qp}
      />
    </group>
  );
}
