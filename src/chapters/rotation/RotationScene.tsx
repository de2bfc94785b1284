import { useT } from '../../components/useT';
import { type Derived, dot, IDENTITY, type Quat, vectorPart } from '../../quaternion';
import { Arrow } from '../../scene/Arrow';
import { AxisHandle } from '../../scene/AxisHandle';
import { AxisLine } from '../../scene/AxisLine';
import { Cone } from '../../scene/Cone';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { Cylinder } from '../../scene/Cylinder';
import { FrameGroup } from '../../scene/FrameGroup';
import { PALETTE } from '../../scene/palette';
import { TraceLine } from '../../scene/TraceLine';
import { type AppState, useStore } from '../../state/store';
import { ROTATION_COLORS } from './colors';
import { asConjStep, cylinderFor, shownInStep } from './model';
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

/** The chapter offers the world and q's frame; a p-frame chosen elsewhere shows as the world. */
export function rotationFrame(d: Derived, s: AppState): Quat {
  return s.frame === 'q' ? d.qFrame.rotation : IDENTITY;
}

/**
 * q p q⁻¹ (DESIGN.md geometry 4): the arrow sweeps a cone about n and its tip runs on a circle
 * of the cylinder about n. In two steps, p → p q⁻¹ (right action of q⁻¹, the perpendicular
 * part turned by +φ) and p q⁻¹ → q (p q⁻¹) (left action of q, another +φ), each a move along
 * the cylinder with its own trace.
 */
export function RotationScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  const step = asConjStep(useConjStep());
  const shown = shownInStep(step);
  return (
    <FrameGroup pick={rotationFrame}>
      <CoordinateAxes visible={show.axes} />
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
        visible={show.cylinder}
        // The store's current step (a closure over the rendered one would lag by a change).
        pick={(d) => cylinderFor(d, asConjStep(rotationState.get().step))}
        ringAt={(d, s) =>
          dot(vectorPart(asConjStep(rotationState.of(s).step) === 1 ? d.pqInv : d.qpqInv), d.n)
        }
      />
      <Cone color={ROTATION_COLORS.cone} visible={show.cone && shown.qpqInv} pick={(d) => d.cone} />
      <TraceLine
        capacity={WHOLE_CIRCLE_SAMPLES}
        color={PALETTE.path}
        width={1.5}
        opacity={0.6}
        visible={show.path && shown.qpqInv}
        fill={fillWholeCircle}
      />
      <TraceLine
        capacity={CIRCLE_CAPACITY}
        color={PALETTE.trace}
        width={3}
        visible={show.trace && step === 0}
        fill={(points, d, s) => fillCircleTrace(points, d, s.phiTrace)}
      />
      <TraceLine
        capacity={STEP_CAPACITY}
        color={ROTATION_COLORS.stepOneTrace}
        width={3}
        visible={show.trace && step >= 1}
        fill={(points, d, s) => fillStepOne(points, d, s.phi)}
      />
      <TraceLine
        capacity={STEP_CAPACITY}
        color={PALETTE.trace}
        width={3}
        visible={show.trace && step === 2}
        fill={(points, d, s) => fillStepTwo(points, d, s.phi)}
      />
      <Arrow color={PALETTE.q} label={t('object.q')} pick={(d) => vectorPart(d.q)} />
      <Arrow color={PALETTE.p} label={t('object.p')} pick={(d) => vectorPart(d.p)} />
      <Arrow
        color={ROTATION_COLORS.pqInv}
        label={t('rotation.label.pqInv')}
        visible={shown.pqInv}
        pick={(d) => vectorPart(d.pqInv)}
      />
      <Arrow
        color={ROTATION_COLORS.qpqInv}
        label={t('rotation.label.qpqInv')}
        visible={shown.qpqInv}
        pick={(d) => vectorPart(d.qpqInv)}
      />
      <Arrow
        color={ROTATION_COLORS.qInvP}
        label={t('rotation.label.qInvP')}
        visible={show.compare}
        pick={(d) => vectorPart(d.qInvP)}
      />
      <Arrow
        color={ROTATION_COLORS.qInvPq}
        label={t('rotation.label.qInvPq')}
        visible={show.compare}
        pick={(d) => vectorPart(d.qInvPq)}
      />
      <AxisHandle which="n" color={PALETTE.q} label={t('object.axisN')} pick={(d) => d.n} />
      <AxisHandle which="m" color={PALETTE.p} label={t('object.axisM')} pick={(d) => d.m} />
    </FrameGroup>
  );
}
