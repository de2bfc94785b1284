import { useT } from '../../components/useT';
import {
  conjugationTraceInto,
  dot,
  leftActionTraceInto,
  rightActionTraceInto,
  vectorPart,
} from '../../quaternion';
import { Arrow } from '../../scene/Arrow';
import { AxisHandle } from '../../scene/AxisHandle';
import { AxisLine } from '../../scene/AxisLine';
import { Cone } from '../../scene/Cone';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { Cylinder } from '../../scene/Cylinder';
import { FrameGroup } from '../../scene/FrameGroup';
import { chosenFrame } from '../../scene/framePick';
import { PALETTE } from '../../scene/palette';
import { TraceLine } from '../../scene/TraceLine';
import { useStore } from '../../state/store';
import { ROTATION_COLORS } from './colors';
import { asConjStep, SAMPLES_PER_TURN, samplesFor, shownInStep } from './model';

/** The circle's trace: φ may span a full turn, so 2φ spans two. */
const CIRCLE_CAPACITY = 2 * SAMPLES_PER_TURN + 2;
/** A step's trace: its angle runs over |φ| ≤ π, half a turn. */
const STEP_CAPACITY = SAMPLES_PER_TURN / 2 + 2;

/**
 * q p q⁻¹ (DESIGN.md geometry 4): the arrow sweeps a cone about n and its tip runs on a circle
 * of the cylinder about n. In two steps, p → p q⁻¹ (right action of q⁻¹, the perpendicular
 * part turned by +φ) and p q⁻¹ → q (p q⁻¹) (left action of q, another +φ), each a move along
 * the cylinder with its own trace.
 */
export function RotationScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  const step = asConjStep(useStore((s) => s.conjStep));
  const shown = shownInStep(step);
  return (
    <FrameGroup pick={chosenFrame}>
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
        pick={(d) => d.leftCylinder}
        ringAt={(d, s) => dot(vectorPart(asConjStep(s.conjStep) === 1 ? d.pqInv : d.qpqInv), d.n)}
      />
      <Cone color={ROTATION_COLORS.cone} visible={show.cone && shown.qpqInv} pick={(d) => d.cone} />
      <TraceLine
        capacity={SAMPLES_PER_TURN / 2 + 1}
        color={PALETTE.path}
        width={1.5}
        opacity={0.6}
        visible={show.path && shown.qpqInv}
        fill={(points, d) => {
          // φ over half a turn is 2φ over a whole one: the full circle.
          conjugationTraceInto(points, d.n, d.p, 0, Math.PI, SAMPLES_PER_TURN / 2 + 1);
          return SAMPLES_PER_TURN / 2 + 1;
        }}
      />
      <TraceLine
        capacity={CIRCLE_CAPACITY}
        color={PALETTE.trace}
        width={3}
        visible={show.trace && step === 0}
        fill={(points, d, s) => {
          const { from, to } = s.phiTrace;
          const count = Math.min(samplesFor(2 * (to - from)), CIRCLE_CAPACITY);
          if (count === 0) return 0;
          conjugationTraceInto(points, d.n, d.p, from, to, count);
          return count;
        }}
      />
      <TraceLine
        capacity={STEP_CAPACITY}
        color={ROTATION_COLORS.stepOneTrace}
        width={3}
        visible={show.trace && step >= 1}
        fill={(points, d, s) => {
          const count = Math.min(samplesFor(s.phi), STEP_CAPACITY);
          if (count === 0) return 0;
          // p (cos t + n sin t) for t from 0 to −φ ends at p q⁻¹.
          rightActionTraceInto(points, d.p, d.n, 0, -s.phi, count);
          return count;
        }}
      />
      <TraceLine
        capacity={STEP_CAPACITY}
        color={PALETTE.trace}
        width={3}
        visible={show.trace && step === 2}
        fill={(points, d, s) => {
          const count = Math.min(samplesFor(s.phi), STEP_CAPACITY);
          if (count === 0) return 0;
          // (cos t + n sin t) p q⁻¹ for t from 0 to φ ends at q p q⁻¹.
          leftActionTraceInto(points, d.n, d.pqInv, 0, s.phi, count);
          return count;
        }}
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
