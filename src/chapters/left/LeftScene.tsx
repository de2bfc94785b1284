import { useT } from '../../components/useT';
import { dot, vectorPart } from '../../quaternion';
import { LEFT_ACTION, VisitedTrace, WholePath } from '../../scene/ActionTraces';
import { Arrow } from '../../scene/Arrow';
import { AxisHandle } from '../../scene/AxisHandle';
import { AxisLine } from '../../scene/AxisLine';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { Cylinder } from '../../scene/Cylinder';
import { FrameGroup } from '../../scene/FrameGroup';
import { chosenFrame } from '../../scene/framePick';
import { PALETTE } from '../../scene/palette';
import { ProductScalarBars } from '../../scene/ScalarBar';
import { useStore } from '../../state/store';

/**
 * The left action (DESIGN.md geometry 1): as φ runs, vec(qp) runs on the cylinder about n of
 * radius |vec p⊥n| and its tip traces an ellipse.
 */
export function LeftScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  return (
    <>
      {/* The axes stay fixed: a frame turns the objects, so that in the q-frame n lies on z. */}
      <CoordinateAxes visible={show.axes} />
      <FrameGroup pick={chosenFrame}>
        <AxisLine
          color={PALETTE.q}
          label="n"
          pick={(d) => ({
            axis: d.n,
            halfLength: d.leftCylinder.halfHeight + 0.25,
            emphasis: d.leftCylinder.radius < 1e-4,
          })}
        />
        <Cylinder
          color={PALETTE.cylinder}
          visible={show.cylinder}
          pick={(d) => d.leftCylinder}
          ringAt={(d) => dot(vectorPart(d.qp), d.n)}
        />
        <WholePath sample={LEFT_ACTION} visible={show.path} />
        <VisitedTrace sample={LEFT_ACTION} range={(s) => s.phiTrace} visible={show.trace} />
        <Arrow color={PALETTE.q} label={t('object.q')} pick={(d) => vectorPart(d.q)} />
        <Arrow color={PALETTE.p} label={t('object.p')} pick={(d) => vectorPart(d.p)} />
        <Arrow color={PALETTE.product} label={t('object.qp')} pick={(d) => vectorPart(d.qp)} />
        <ProductScalarBars />
        <AxisHandle which="n" color={PALETTE.q} label={t('object.axisN')} pick={(d) => d.n} />
        <AxisHandle which="m" color={PALETTE.p} label={t('object.axisM')} pick={(d) => d.m} />
      </FrameGroup>
    </>
  );
}
