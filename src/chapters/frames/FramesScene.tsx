import { useT } from '../../components/useT';
import { vectorPart } from '../../quaternion';
import { LEFT_ACTION, VisitedTrace } from '../../scene/ActionTraces';
import { Arrow } from '../../scene/Arrow';
import { AxisLine } from '../../scene/AxisLine';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { FrameGroup } from '../../scene/FrameGroup';
import { PALETTE } from '../../scene/palette';
import { UnitSphere } from '../../scene/UnitSphere';
import { useStore } from '../../state/store';
import {
  framesRotation,
  highlightedTurn,
  TURN_AXES,
  TURN_AXIS_VECTORS,
  TURN_COLOR,
  turnsOf,
} from './model';
import { framesState, useFrameStep } from './state';

/**
 * The three alignment turns of §6. The coordinate axes (and the sphere's grid) stay still: they
 * are the axes of the frame being built. Everything that belongs to q and p turns inside one
 * FrameGroup, so each step is seen as a turn of the whole picture about one fixed axis.
 */
export function FramesScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  const step = useFrameStep();
  const { index, made } = highlightedTurn(step);
  const axis = TURN_AXES[index] ?? 'y';
  const turnLabel = made
    ? t('frames.axisMade', { k: index + 1, axis })
    : t('frames.axisNext', { axis });
  return (
    <>
      <CoordinateAxes visible={show.axes} />
      <UnitSphere visible={show.sphere} />
      <AxisLine
        color={TURN_COLOR}
        label={turnLabel}
        // Read the step from the state, not from this render: the update runs before React does.
        pick={(_, s) => {
          const about = TURN_AXES[highlightedTurn(framesState.of(s).step).index] ?? 'y';
          // Past the coordinate axis' own label; shorter up z, where the view ends sooner.
          return {
            axis: TURN_AXIS_VECTORS[about],
            halfLength: about === 'z' ? 1.55 : 1.8,
            emphasis: true,
          };
        }}
      />
      <FrameGroup
        pick={(d, s) => framesRotation(d, turnsOf(s))}
        // Each turn made or undone is animated, as is a switch of frame.
        choice={(s) => `${s.frame} ${framesState.of(s).step}`}
      >
        <AxisLine
          color={PALETTE.q}
          label="n"
          pick={(d) => ({ axis: d.n, halfLength: 1.25, emphasis: false })}
        />
        <AxisLine
          color={PALETTE.p}
          label="m"
          pick={(d) => ({ axis: d.m, halfLength: 1.25, emphasis: false })}
        />
        <VisitedTrace
          sample={LEFT_ACTION}
          range={(s) => s.phiTrace}
          visible={show.trace}
          width={2.5}
        />
        <Arrow color={PALETTE.q} label={t('object.q')} pick={(d) => vectorPart(d.q)} />
        <Arrow color={PALETTE.p} label={t('object.p')} pick={(d) => vectorPart(d.p)} />
        <Arrow color={PALETTE.product} label={t('object.qp')} pick={(d) => vectorPart(d.qp)} />
      </FrameGroup>
    </>
  );
}
