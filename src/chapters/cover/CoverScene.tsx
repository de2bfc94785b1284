import { useT } from '../../components/useT';
import { AxisLine } from '../../scene/AxisLine';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { RotationBall } from '../../scene/RotationBall';
import { StripMesh } from '../../scene/StripMesh';
import { TurnedSolid } from '../../scene/TurnedSolid';
import { useStore } from '../../state/store';
import { COVER_COLORS } from './colors';
import {
  BELT_DIE,
  BELT_SECTIONS,
  beltDiePose,
  beltTime,
  coverLoop,
  coverView,
  DIE,
  fillBelt,
  frameOfN,
  WALL,
  wallPose,
} from './model';
import { coverState, useCover } from './state';

const ORIGIN = { x: 0, y: 0, z: 0 };

/**
 * One of three pictures, each updated in place from the live φ: the die turned by q p q⁻¹ about
 * the axis n; the ball of rotations with the loop of the belt's cross-section at s; the belt from
 * the wall to the die, its cross-sections turned by R(H_n(s, t)).
 */
export function CoverScene() {
  const t = useT();
  const view = useCover((s) => s.view);
  const show = useStore((s) => s.show);
  return (
    <group>
      <CoordinateAxes visible={show.axes && view !== 'belt'} />
      <AxisLine
        color={COVER_COLORS.axis}
        label="n"
        visible={view === 'die'}
        pick={(d) => ({ axis: d.n, halfLength: 1.25, emphasis: false })}
      />
      {view === 'die' && <TurnedSolid model={DIE} pick={(d) => ({ rotation: d.q, at: ORIGIN })} />}
      {view === 'ball' && (
        <RotationBall
          color={COVER_COLORS.q}
          pathColor={COVER_COLORS.loop}
          pointLabel={t('cover.label.rotation')}
          antipodeLabel={t('cover.label.same')}
          path={(d, s) => coverLoop(d, coverState.of(s))}
          point={(d, s) => coverView(d, s.phi, coverState.of(s)).ballPoint}
        />
      )}
      {view === 'belt' && (
        <>
          <TurnedSolid model={WALL} pick={(d) => wallPose(frameOfN(d))} />
          <StripMesh
            capacity={BELT_SECTIONS}
            front={COVER_COLORS.beltFront}
            back={COVER_COLORS.beltBack}
            fill={(positions, normals, d, s) =>
              fillBelt(frameOfN(d), beltTime(s.phi, coverState.of(s).half), positions, normals)
            }
          />
          <TurnedSolid
            model={BELT_DIE}
            pick={(d, s) => beltDiePose(frameOfN(d), beltTime(s.phi, coverState.of(s).half))}
          />
        </>
      )}
    </group>
  );
}
