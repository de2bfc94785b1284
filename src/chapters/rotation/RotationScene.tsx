import { useT } from '../../components/useT';
import { dot, vectorPart } from '../../quaternion';
import { Arrow } from '../../scene/Arrow';
import { AxisHandle } from '../../scene/AxisHandle';
import { AxisLine } from '../../scene/AxisLine';
import { Cone } from '../../scene/Cone';
import { Cylinder } from '../../scene/Cylinder';
import { FrameGroup } from '../../scene/FrameGroup';
import { chosenFrame } from '../../scene/framePick';
import { PALETTE } from '../../scene/palette';
import { ScalarBar } from '../../scene/ScalarBar';
import { TraceLine } from '../../scene/TraceLine';
import { useStore } from '../../state/store';
import { ROTATION_COLORS } from './colors';
import { cylinderFor, shownInStep, stepIn, turnedAxes } from './model';
import { productName } from './names';
import { rotationState, useConjStep } from './state';
import {
  CIRCLE_CAPACITY,
  fillCircleTrace,
  fillStepOne,
  fillStepTwo,
  fillWholeCircle,
  STEP_CAPACITY,
  WHOLE_CIRCLE_SAMPLES,
} from './traces';

/**
 * The frame turned by q, for the passive sense: x′, y′, z′ = R(q) e_x, R(q) e_y, R(q) e_z,
 * turning by 2φ about n while p stays put. q⁻¹ p q lists p's components along them.
 */
function TurnedFrame() {
  return (
    <>
      <Arrow color={ROTATION_COLORS.xPrime} label="x′" pick={(d) => turnedAxes(d).x} />
      <Arrow color={ROTATION_COLORS.yPrime} label="y′" pick={(d) => turnedAxes(d).y} />
      <Arrow color={ROTATION_COLORS.zPrime} label="z′" pick={(d) => turnedAxes(d).z} />
    </>
  );
}

/**
 * Active, q p q⁻¹ (DESIGN.md geometry 4): the arrow sweeps a cone about n and its tip runs on a
 * circle of the cylinder about n. In two steps, p → p q⁻¹ (right action of q⁻¹, the
 * perpendicular part turned by +φ) and p q⁻¹ → q (p q⁻¹) (left action of q, another +φ), each a
 * move along the cylinder with its own trace. Passive, q⁻¹ p q: the frame turns and p stays;
 * the comparison draws the active turns q⁻¹ p q (by −2φ) and q p q⁻¹ (by +2φ).
 */
export function RotationScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  const passive = useStore((s) => s.sense === 'passive');
  const jpl = useStore((s) => s.product === 'jpl');
  // Each product labelled as the readouts name it: in JPL's way under JPL's product.
  const name = (id: 'pqInv' | 'qpqInv' | 'qInvP' | 'qInvPq') =>
    jpl ? productName(id, true) : t(`rotation.label.${id}`);
  const step = stepIn(useConjStep(), passive ? 'passive' : 'active');
  const shown = shownInStep(step);
  // Passive: no cone, cylinder or traces (p does not move); the q p q⁻¹ arrow only to compare.
  const active = !passive;
  const result = active || show.compare;
  return (
    <FrameGroup pick={chosenFrame} axes={show.axes}>
      <AxisLine
        color={PALETTE.q}
        label="n"
        pick={(d) => ({
          axis: d.n,
          halfLength: Math.max(d.leftCylinder.halfHeight + 0.25, 1.2),
          emphasis: d.cone.radius < 1e-4,
        })}
      />
      <Cylinder
        color={PALETTE.cylinder}
        visible={active && show.cylinder}
        // The store's current step (a closure over the rendered one would lag by a change).
        pick={(d, s) => cylinderFor(d, stepIn(rotationState.get().step, s.sense))}
        ringAt={(d, s) =>
          dot(vectorPart(stepIn(rotationState.of(s).step, s.sense) === 1 ? d.pqInv : d.qpqInv), d.n)
        }
      />
      <Cone
        color={ROTATION_COLORS.cone}
        visible={active && show.cone && shown.qpqInv}
        pick={(d) => d.cone}
      />
      <TraceLine
        capacity={WHOLE_CIRCLE_SAMPLES}
        color={PALETTE.path}
        width={1.5}
        opacity={0.6}
        visible={active && show.path && shown.qpqInv}
        fill={fillWholeCircle}
      />
      <TraceLine
        capacity={CIRCLE_CAPACITY}
        color={PALETTE.trace}
        width={3}
        visible={active && show.trace && step === 0}
        fill={(points, d, s) => fillCircleTrace(points, d, s.phiTrace)}
      />
      <TraceLine
        capacity={STEP_CAPACITY}
        color={ROTATION_COLORS.stepOneTrace}
        width={3}
        visible={active && show.trace && step >= 1}
        fill={(points, d, s) => fillStepOne(points, d, s.phi)}
      />
      <TraceLine
        capacity={STEP_CAPACITY}
        color={PALETTE.trace}
        width={3}
        visible={active && show.trace && step === 2}
        fill={(points, d, s) => fillStepTwo(points, d, s.phi)}
      />
      <Arrow color={PALETTE.q} label={t('object.q')} pick={(d) => vectorPart(d.q)} />
      <Arrow color={PALETTE.p} label={t('object.p')} pick={(d) => vectorPart(d.p)} />
      <Arrow
        color={ROTATION_COLORS.pqInv}
        label={name('pqInv')}
        visible={shown.pqInv}
        pick={(d) => vectorPart(d.pqInv)}
      />
      <Arrow
        color={ROTATION_COLORS.qpqInv}
        label={name('qpqInv')}
        visible={shown.qpqInv && result}
        pick={(d) => vectorPart(d.qpqInv)}
      />
      {passive && <TurnedFrame />}
      <ScalarBar color={PALETTE.p} pick={(d) => d.p} />
      <ScalarBar color={ROTATION_COLORS.pqInv} visible={shown.pqInv} pick={(d) => d.pqInv} />
      <ScalarBar
        color={ROTATION_COLORS.qpqInv}
        visible={shown.qpqInv && result}
        pick={(d) => d.qpqInv}
      />
      <Arrow
        color={ROTATION_COLORS.qInvP}
        label={name('qInvP')}
        visible={active && show.compare}
        pick={(d) => vectorPart(d.qInvP)}
      />
      <Arrow
        color={ROTATION_COLORS.qInvPq}
        label={name('qInvPq')}
        visible={show.compare}
        pick={(d) => vectorPart(d.qInvPq)}
      />
      <AxisHandle which="n" color={PALETTE.q} label={t('object.axisN')} pick={(d) => d.n} />
      <AxisHandle which="m" color={PALETTE.p} label={t('object.axisM')} pick={(d) => d.m} />
    </FrameGroup>
  );
}
