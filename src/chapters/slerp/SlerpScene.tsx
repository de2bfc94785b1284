import { useT } from '../../components/useT';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { RotationBall } from '../../scene/RotationBall';
import { TurnedSolid } from '../../scene/TurnedSolid';
import type { AppState } from '../../state/store';
import { useStore } from '../../state/store';
import { BallMark, BallTrace } from './BallTrace';
import { SLERP_COLORS } from './colors';
import { DIE, slerpModel, slerpNow, timeOf } from './model';
import { slerpState, useSlerp } from './state';

const ORIGIN = { x: 0, y: 0, z: 0 };

const modelOf = (s: AppState) => slerpModel(slerpState.of(s));
const nowOf = (s: AppState) => slerpNow(modelOf(s), timeOf(s.phi));

/**
 * The ball of rotations with the four ways from q₀ to q₁ (slerp short and solid, slerp long and
 * faint, the Euler blend; nlerp runs on slerp's own arc, so only its point is drawn), each point
 * moving with t; or the die turned by the way it follows.
 */
export function SlerpScene() {
  const t = useT();
  const view = useSlerp((s) => s.view);
  const show = useStore((s) => s.show);
  const model = useSlerp((s) => slerpModel(s));
  return (
    <group>
      <CoordinateAxes visible={show.axes} />
      {view === 'die' && (
        <TurnedSolid
          model={DIE}
          pick={(_d, s) => ({ rotation: nowOf(s).at[slerpState.of(s).follow], at: ORIGIN })}
        />
      )}
      {view === 'ball' && (
        <>
          <BallTrace
            path={(s) => modelOf(s).balls.long}
            point={(s) => nowOf(s).ballAt.long}
            label={t('slerp.label.long')}
            color={SLERP_COLORS.long}
            opacity={0.45}
            width={2}
          />
          <BallTrace
            path={(s) => modelOf(s).balls.euler}
            point={(s) => nowOf(s).ballAt.euler}
            label={t('slerp.label.euler')}
            color={SLERP_COLORS.euler}
            width={2}
          />
          <BallTrace
            path={(s) => modelOf(s).balls.nlerp}
            point={(s) => nowOf(s).ballAt.nlerp}
            label={t('slerp.label.nlerp')}
            color={SLERP_COLORS.nlerp}
            line={false}
          />
          <RotationBall
            color={SLERP_COLORS.short}
            pathColor={SLERP_COLORS.short}
            pointLabel={t('slerp.label.short')}
            antipodeLabel={t('slerp.label.same')}
            path={(_d, s) => modelOf(s).balls.short}
            point={(_d, s) => nowOf(s).ballAt.short}
          />
          <BallMark at={model.ball0} label="q₀" color={SLERP_COLORS.q0} />
          <BallMark at={model.ball1} label="q₁" color={SLERP_COLORS.q1} />
        </>
      )}
    </group>
  );
}
