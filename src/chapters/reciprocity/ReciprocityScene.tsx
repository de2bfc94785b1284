import { useT } from '../../components/useT';
import { dot, type Vec3, vectorPart, ZERO_RADIUS } from '../../quaternion';
import { LEFT_ACTION, RIGHT_ACTION, VisitedTrace } from '../../scene/ActionTraces';
import { Arrow } from '../../scene/Arrow';
import { AxisHandle } from '../../scene/AxisHandle';
import { AxisLine } from '../../scene/AxisLine';
import { Cylinder } from '../../scene/Cylinder';
import { FrameGroup } from '../../scene/FrameGroup';
import { chosenFrame } from '../../scene/framePick';
import { GreatArc } from '../../scene/GreatArc';
import { PALETTE } from '../../scene/palette';
import { ProductScalarBars } from '../../scene/ScalarBar';
import { UnitSphere } from '../../scene/UnitSphere';
import { useStore } from '../../state/store';
import { ARC_COLOR } from './colors';
import { type Corner, triangleOf } from './model';

const SIDES: readonly (readonly [Corner, Corner])[] = [
  ['q', 'p'],
  ['p', 'qp'],
  ['qp', 'q'],
];

/**
 * Reciprocity (DESIGN.md geometry 3): the one product qp on the cylinder about n (left action)
 * and on the cylinder about m (right action) at once, with the spherical triangle (geometry 7).
 */
export function ReciprocityScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  return (
    <FrameGroup pick={chosenFrame} axes={show.axes} still={<UnitSphere visible={show.sphere} />}>
      <AxisLine
        color={PALETTE.q}
        label="n"
        pick={(d) => ({
          axis: d.n,
          halfLength: d.leftCylinder.halfHeight + 0.25,
          emphasis: d.leftCylinder.radius < ZERO_RADIUS,
        })}
      />
      <AxisLine
        color={PALETTE.p}
        label="m"
        pick={(d) => ({
          axis: d.m,
          halfLength: d.rightCylinder.halfHeight + 0.25,
          emphasis: d.rightCylinder.radius < ZERO_RADIUS,
        })}
      />
      <Cylinder
        color={PALETTE.q}
        visible={show.cylinder}
        pick={(d) => d.leftCylinder}
        ringAt={(d) => dot(vectorPart(d.qp), d.n)}
      />
      <Cylinder
        color={PALETTE.p}
        visible={show.cylinderM}
        pick={(d) => d.rightCylinder}
        ringAt={(d) => dot(vectorPart(d.qp), d.m)}
      />
      <VisitedTrace sample={LEFT_ACTION} range={(s) => s.phiTrace} visible={show.trace} />
      <VisitedTrace sample={RIGHT_ACTION} range={(s) => s.thetaTrace} visible={show.trace} />
      {SIDES.map(([from, to]) => (
        <GreatArc
          key={`${from}-${to}`}
          color={ARC_COLOR}
          visible={show.arcs}
          pick={(d): readonly [Vec3, Vec3] => {
            const { corners } = triangleOf(d);
            return [corners[from], corners[to]];
          }}
        />
      ))}
      <Arrow color={PALETTE.q} label={t('object.q')} pick={(d) => vectorPart(d.q)} />
      <Arrow color={PALETTE.p} label={t('object.p')} pick={(d) => vectorPart(d.p)} />
      <Arrow color={PALETTE.product} label={t('object.qp')} pick={(d) => vectorPart(d.qp)} />
      <ProductScalarBars />
      <AxisHandle which="n" color={PALETTE.q} label={t('object.axisN')} pick={(d) => d.n} />
      <AxisHandle which="m" color={PALETTE.p} label={t('object.axisM')} pick={(d) => d.m} />
    </FrameGroup>
  );
}
