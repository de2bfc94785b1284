import { useT } from '../../components/useT';
import { dot, vectorPart, ZERO_RADIUS } from '../../quaternion';
import { RIGHT_ACTION, VisitedTrace, WholePath } from '../../scene/ActionTraces';
import { Arrow } from '../../scene/Arrow';
import { AxisHandle } from '../../scene/AxisHandle';
import { AxisLine } from '../../scene/AxisLine';
import { Cylinder } from '../../scene/Cylinder';
import { FrameGroup } from '../../scene/FrameGroup';
import { chosenFrame } from '../../scene/framePick';
import { PALETTE } from '../../scene/palette';
import { ProductScalarBars } from '../../scene/ScalarBar';
import { useStore } from '../../state/store';

/**
 * The right action (DESIGN.md geometry 2): as θ runs, vec(qp) runs on the cylinder about m of
 * radius |vec q⊥m|, turning by −θ, and its tip traces an ellipse.
 */
export function RightScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  return (
    <FrameGroup pick={chosenFrame} axes={show.axes}>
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
        color={PALETTE.p}
        visible={show.cylinderM}
        pick={(d) => d.rightCylinder}
        ringAt={(d) => dot(vectorPart(d.qp), d.m)}
      />
      <WholePath sample={RIGHT_ACTION} visible={show.path} />
      <VisitedTrace sample={RIGHT_ACTION} range={(s) => s.thetaTrace} visible={show.trace} />
      <Arrow color={PALETTE.q} label={t('object.q')} pick={(d) => vectorPart(d.q)} />
      <Arrow color={PALETTE.p} label={t('object.p')} pick={(d) => vectorPart(d.p)} />
      <Arrow color={PALETTE.product} label={t('object.qp')} pick={(d) => vectorPart(d.qp)} />
      <ProductScalarBars />
      <AxisHandle which="n" color={PALETTE.q} label={t('object.axisN')} pick={(d) => d.n} />
      <AxisHandle which="m" color={PALETTE.p} label={t('object.axisM')} pick={(d) => d.m} />
    </FrameGroup>
  );
}
