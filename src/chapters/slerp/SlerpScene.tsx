import { useT } from '../../components/useT';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { DragToTurn } from '../../scene/DragToTurn';
import { ProjectedPoint } from '../../scene/ProjectedPoint';
import { PALETTE } from '../../scene/palette';
import { RotationBall } from '../../scene/RotationBall';
import { TraceLine } from '../../scene/TraceLine';
import { TurnedSolid } from '../../scene/TurnedSolid';
import { UnitSphere } from '../../scene/UnitSphere';
import type { AppState } from '../../state/store';
import { useStore } from '../../state/store';
import { BallMark, BallTrace } from './BallTrace';
import { SLERP_COLORS } from './colors';
import { DIE, PATH_SAMPLES, SPHERE_DRAWN, slerpModel, slerpNow, timeOf } from './model';
import { beginEndDrag, type SlerpMethod, setEnd, slerpState, useSlerp } from './state';

const ORIGIN = { x: 0, y: 0, z: 0 };

const modelOf = (s: AppState) => slerpModel(slerpState.of(s));
const nowOf = (s: AppState) => slerpNow(modelOf(s), timeOf(s.phi));

/** The die's trackball: a sphere a little over its half diagonal (0.5 √3 ≈ 0.87). */
const DIE_TRACKBALL = 0.9;

/** Line slots per way on the 3-sphere: an arc cut off near −1 is at most two runs. */
const RUN_SLOTS = [0, 1] as const;
const SPHERE_LINE = {
  short: { opacity: 1, width: 2.5 },
  long: { opacity: 0.45, width: 2 },
  euler: { opacity: 1, width: 2 },
} as const;
const SPHERE_DOTS: readonly {
  m: SlerpMethod;
  label: 'slerp.label.short' | 'slerp.label.long' | 'slerp.label.nlerp' | 'slerp.label.euler';
}[] = [
  { m: 'long', label: 'slerp.label.long' },
  { m: 'euler', label: 'slerp.label.euler' },
  { m: 'nlerp', label: 'slerp.label.nlerp' },
  { m: 'short', label: 'slerp.label.short' },
];

function copyRun(out: Float32Array, run: Float32Array | undefined): number {
  if (!run) return 0;
  const count = Math.min(run.length, out.length) / 3;
  out.set(run.subarray(0, 3 * count));
  return count;
}

/**
 * The ways on S³ projected from −1, as in the chapter “The 3-sphere”: 1 at the origin, the pure
 * unit quaternions on the faint unit sphere, q₀, q₁ and −q₁ as points, slerp's two arcs of one
 * great circle (to the nearer and to the farther of ±q₁) and the Euler blend's curve, each
 * with its moving point.
 */
function SphereView() {
  const t = useT();
  const show = useStore((s) => s.show);
  return (
    <>
      <UnitSphere visible={show.sphere} />
      {SPHERE_DRAWN.flatMap((m) =>
        RUN_SLOTS.map((k) => (
          <TraceLine
            key={`${m}-${k}`}
            capacity={PATH_SAMPLES + 1}
            color={SLERP_COLORS[m]}
            width={SPHERE_LINE[m].width}
            opacity={SPHERE_LINE[m].opacity}
            fill={(out, _d, s) => copyRun(out, modelOf(s).sphere.runs[m][k])}
          />
        )),
      )}
      <ProjectedPoint color={PALETTE.axis} label="1" radius={0.035} pick={() => ORIGIN} />
      <ProjectedPoint color={SLERP_COLORS.q0} label="q₀" pick={(_d, s) => modelOf(s).sphere.q0} />
      <ProjectedPoint color={SLERP_COLORS.q1} label="q₁" pick={(_d, s) => modelOf(s).sphere.q1} />
      <ProjectedPoint
        color={SLERP_COLORS.q1}
        label="−q₁"
        pick={(_d, s) => modelOf(s).sphere.minusQ1}
      />
      {SPHERE_DOTS.map(({ m, label }) => (
        <ProjectedPoint
          key={m}
          color={SLERP_COLORS[m]}
          label={t(label)}
          radius={0.045}
          pick={(_d, s) => nowOf(s).sphereAt[m]}
        />
      ))}
    </>
  );
}

/**
 * The 3-sphere view; the ball of rotations with the four ways from q₀ to q₁ (slerp short and solid, slerp long and
 * faint, the Euler blend; nlerp runs on slerp's own arc, so only its point is drawn), each point
 * moving with t; or the die turned by the way it follows.
 */
export function SlerpScene() {
  const t = useT();
  const view = useSlerp((s) => s.view);
  const drag = useSlerp((s) => s.drag);
  const show = useStore((s) => s.show);
  const model = useSlerp((s) => slerpModel(s));
  return (
    <group>
      <CoordinateAxes visible={show.axes} />
      {view === 'die' && (
        <DragToTurn
          radius={DIE_TRACKBALL}
          begin={beginEndDrag}
          turn={(q) => setEnd(slerpState.get().drag === 'q0' ? 0 : 1, q)}
          hint={t(drag === 'q0' ? 'slerp.drag.hint.q0' : 'slerp.drag.hint.q1')}
          color={drag === 'q0' ? SLERP_COLORS.q0 : SLERP_COLORS.q1}
        >
          <TurnedSolid
            model={DIE}
            pick={(_d, s) => ({ rotation: nowOf(s).at[slerpState.of(s).follow], at: ORIGIN })}
          />
        </DragToTurn>
      )}
      {view === 'sphere' && <SphereView />}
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
            // On slerp's path, and on slerp's point at t = 0, 0.5 and 1: a cage round that dot.
            dot={{ radius: 0.085, wireframe: true }}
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
