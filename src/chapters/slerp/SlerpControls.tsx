import { AngleSlider } from '../../components/AngleSlider';
import { AxisControl } from '../../components/AxisControl';
import { ChoiceButtons } from '../../components/ChoiceButtons';
import { NumberSlider } from '../../components/NumberSlider';
import { PlayButton } from '../../components/PlayButton';
import { SpeedControl } from '../../components/SpeedControl';
import { ToggleList } from '../../components/ToggleList';
import { useT } from '../../components/useT';
import {
  degToRad,
  normalizeVec3,
  type Vec3,
  vec3,
  wrapAngle,
  X_AXIS,
  Z_AXIS,
} from '../../quaternion';
import { resetView } from '../../scene/view';
import { useLiveState } from '../../state/live';
import { patchChoices, resetChoices, setPhi, setPlaying, useStore } from '../../state/store';
import { SLERP_COLORS } from './colors';
import { phiOf, timeOf } from './model';
import {
  DRAG_ENDS,
  SLERP_METHODS,
  SLERP_VIEWS,
  type SlerpSlice,
  setDragEnd,
  setEndAngle,
  setEndAxis,
  setFollow,
  setSlerpView,
  slerpState,
  useSlerp,
} from './state';

const VIEW_LABELS = {
  ball: 'slerp.view.ball',
  sphere: 'slerp.view.sphere',
  die: 'slerp.view.die',
} as const;
export const METHOD_LABELS = {
  short: 'slerp.method.short',
  long: 'slerp.method.long',
  nlerp: 'slerp.method.nlerp',
  euler: 'slerp.method.euler',
} as const;

type Ends = Pick<SlerpSlice, 'n0' | 'phi0' | 'n1' | 'phi1'>;
const DIAGONAL: Vec3 = normalizeVec3(vec3(1, 1, 0.4), 'axis');
const TILTED: Vec3 = normalizeVec3(vec3(1, -2, 2), 'axis');

/** Ready-made pairs of orientations, each shown half way (t = 0.5). */
const PRESETS: readonly {
  readonly id: string;
  readonly label:
    | 'slerp.preset.small'
    | 'slerp.preset.wide'
    | 'slerp.preset.flip'
    | 'slerp.preset.opposite'
    | 'slerp.preset.same';
  readonly ends: Ends;
}[] = [
  {
    id: 'small',
    label: 'slerp.preset.small',
    ends: { n0: Z_AXIS, phi0: degToRad(15), n1: DIAGONAL, phi1: degToRad(35) },
  },
  {
    id: 'wide',
    label: 'slerp.preset.wide',
    ends: { n0: Z_AXIS, phi0: 0, n1: TILTED, phi1: degToRad(80) },
  },
  {
    id: 'flip',
    label: 'slerp.preset.flip',
    ends: { n0: Z_AXIS, phi0: degToRad(20), n1: X_AXIS, phi1: degToRad(100) },
  },
  {
    id: 'opposite',
    label: 'slerp.preset.opposite',
    ends: { n0: DIAGONAL, phi0: degToRad(30), n1: DIAGONAL, phi1: degToRad(-150) },
  },
  {
    id: 'same',
    label: 'slerp.preset.same',
    ends: { n0: DIAGONAL, phi0: degToRad(30), n1: DIAGONAL, phi1: degToRad(30) },
  },
];

/** The time t of the interpolation: a slider from 0 to 1 (it sets φ = t · 180°) and play. */
export function TimeControl() {
  const t = useT();
  const time = useLiveState((s) => timeOf(s.phi));
  const playing = useStore((s) => s.playing.phi);
  return (
    <div className="slerp-time">
      <NumberSlider
        label={t('slerp.t.label')}
        inputLabel={t('slerp.t.input')}
        value={time}
        min={0}
        max={1}
        step={0.01}
        digits={2}
        color={SLERP_COLORS.short}
        onChange={(v) => setPhi(phiOf(v))}
      />
      <PlayButton
        playing={playing}
        onToggle={() => setPlaying('phi', !playing)}
        playLabel={t('control.play', { name: 't' })}
        pauseLabel={t('control.pause', { name: 't' })}
      />
      <p className="hint">{t('slerp.t.hint')}</p>
    </div>
  );
}

function EndControls({ end }: { readonly end: 0 | 1 }) {
  const t = useT();
  const axis = useSlerp((s) => (end === 0 ? s.n0 : s.n1));
  const phi = useSlerp((s) => (end === 0 ? s.phi0 : s.phi1));
  const name = end === 0 ? 'q₀' : 'q₁';
  const color = end === 0 ? SLERP_COLORS.q0 : SLERP_COLORS.q1;
  return (
    <fieldset className="slerp-end">
      <legend className="control-label">{t(end === 0 ? 'slerp.end.q0' : 'slerp.end.q1')}</legend>
      <AngleSlider
        value={phi}
        onChange={(v) => setEndAngle(end, v)}
        label={t('slerp.end.angle', { name })}
        symbol={end === 0 ? 'φ₀' : 'φ₁'}
        color={color}
        rotationNote
      />
      <AxisControl value={axis} onChange={(v) => setEndAxis(end, v)} name={name} color={color} />
    </fieldset>
  );
}

/**
 * The picture (ball, die), the time t with play, the two orientations by angle and axis, the
 * sign of q₁, which way the die follows, presets, speed, reset and what to show.
 */
export function SlerpControls() {
  const t = useT();
  const view = useSlerp((s) => s.view);
  const follow = useSlerp((s) => s.follow);
  const drag = useSlerp((s) => s.drag);
  return (
    <>
      <ChoiceButtons
        className="slerp-views"
        legend={t('slerp.view.legend')}
        choices={SLERP_VIEWS}
        chosen={view}
        onChoose={setSlerpView}
        label={(id) => t(VIEW_LABELS[id])}
      />
      <TimeControl />
      <EndControls end={0} />
      <EndControls end={1} />
      <div className="button-row wrap">
        <button
          type="button"
          onClick={() => {
            const s = slerpState.get();
            setEndAngle(1, wrapAngle(s.phi1 + Math.PI));
          }}
        >
          {t('slerp.negate')}
        </button>
      </div>
      {view === 'die' && (
        <ChoiceButtons
          className="slerp-drag"
          legend={t('slerp.drag.legend')}
          choices={DRAG_ENDS}
          chosen={drag}
          onChoose={setDragEnd}
          label={(id) => (id === 'q0' ? 'q₀' : 'q₁')}
        >
          <p className="hint">{t('slerp.drag.note')}</p>
        </ChoiceButtons>
      )}
      {view === 'die' && (
        <ChoiceButtons
          className="slerp-follow"
          legend={t('slerp.follow.legend')}
          choices={SLERP_METHODS}
          chosen={follow}
          onChoose={setFollow}
          label={(id) => t(METHOD_LABELS[id])}
        />
      )}
      <fieldset className="slerp-presets">
        <legend className="control-label">{t('slerp.preset.legend')}</legend>
        <div className="button-row wrap">
          {PRESETS.map((p) => (
            <button
              key={p.id}
              type="button"
              onClick={() => {
                slerpState.patch(p.ends);
                patchChoices({ phi: Math.PI / 2 });
              }}
            >
              {t(p.label)}
            </button>
          ))}
        </div>
      </fieldset>
      <SpeedControl />
      <div className="button-row wrap">
        <button type="button" onClick={resetView}>
          {t('control.resetView')}
        </button>
        <button type="button" onClick={resetChoices}>
          {t('control.reset')}
        </button>
      </div>
      <ToggleList
        items={[
          ...(view === 'sphere' ? [{ id: 'sphere', label: 'slerp.toggle.sphere' } as const] : []),
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
        ]}
      />
    </>
  );
}
