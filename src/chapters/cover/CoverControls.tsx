import { useEffect, useSyncExternalStore } from 'react';
import { ChoiceButtons } from '../../components/ChoiceButtons';
import { CommonControls } from '../../components/CommonControls';
import { NumberSlider } from '../../components/NumberSlider';
import { PlayButton } from '../../components/PlayButton';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';
import { useT } from '../../components/useT';
import { degToRad, Z_AXIS } from '../../quaternion';
import { prefersReducedMotion } from '../../state/motion';
import { startSweep, stopSweep, subscribeSweep, sweeping } from '../../state/playhead';
import { patchChoices } from '../../state/store';
import {
  COVER_VIEWS,
  type CoverSlice,
  coverState,
  setCoverView,
  setHalfTurn,
  setShrink,
  useCover,
} from './state';

const VIEW_LABELS = {
  die: 'cover.view.die',
  ball: 'cover.view.ball',
  belt: 'cover.view.belt',
} as const;

/** Ready-made states: a picture, its choices, and q about the vertical axis. */
const PRESETS: readonly {
  readonly id: string;
  readonly label: 'cover.preset.minusOne' | 'cover.preset.twist' | 'cover.preset.shrunk';
  readonly phi: number;
  readonly slice: CoverSlice;
}[] = [
  {
    id: 'minusOne',
    label: 'cover.preset.minusOne',
    phi: Math.PI,
    slice: { view: 'die', half: false, shrink: 0 },
  },
  {
    id: 'twist',
    label: 'cover.preset.twist',
    phi: Math.PI,
    slice: { view: 'belt', half: false, shrink: 0 },
  },
  {
    id: 'shrunk',
    label: 'cover.preset.shrunk',
    phi: degToRad(120),
    slice: { view: 'ball', half: false, shrink: 0.5 },
  },
];

const SHRINK_SWEEP = 'cover.shrink';
/** The shrink runs from the loop to a point in 4 s at speed 1. */
const SHRINK_RATE = 0.25;

/** Plays the shrink there and back in the render loop (playhead.ts); reduced motion jumps. */
function toggleShrink(playing: boolean): void {
  if (playing) {
    stopSweep();
    return;
  }
  const from = coverState.get().shrink;
  if (prefersReducedMotion()) {
    setShrink(from < 1 ? 1 : 0);
    return;
  }
  startSweep({
    slice: coverState.id,
    key: 'shrink',
    defaults: coverState.defaults,
    from,
    rate: SHRINK_RATE,
    commit: (value) => setShrink(Math.round(value * 1000) / 1000),
  });
}

/**
 * The picture (die, ball, belt), q's angle with play and its axis, whether the object turns
 * 720° or 360°, the shrink of the loop in the ball with its play, presets, and what to show.
 */
export function CoverControls() {
  const t = useT();
  const view = useCover((s) => s.view);
  const half = useCover((s) => s.half);
  const shrink = coverState.useLive((s) => s.shrink);
  const shrinking = useSyncExternalStore(subscribeSweep, sweeping) === SHRINK_SWEEP;
  // The shrink plays only in the ball: another picture stops it where it is.
  useEffect(() => {
    if (view !== 'ball' && sweeping() === SHRINK_SWEEP) stopSweep();
  }, [view]);
  return (
    <>
      <ChoiceButtons
        className="cover-views"
        legend={t('cover.view.legend')}
        choices={COVER_VIEWS}
        chosen={view}
        onChoose={setCoverView}
        label={(id) => t(VIEW_LABELS[id])}
      />
      {/* No 2φ note under the slider: the readouts count 2φ on from 0 to 720°. */}
      <QuatControls which="q" />
      {view !== 'die' && (
        <fieldset className="cover-turn">
          <legend className="control-label">{t('cover.turn.legend')}</legend>
          <div className="button-row wrap">
            <button type="button" aria-pressed={!half} onClick={() => setHalfTurn(false)}>
              {t('cover.turn.full')}
            </button>
            <button type="button" aria-pressed={half} onClick={() => setHalfTurn(true)}>
              {t('cover.turn.half')}
            </button>
          </div>
          <p className="hint">{t(half ? 'cover.turn.halfHint' : 'cover.turn.fullHint')}</p>
        </fieldset>
      )}
      {view === 'ball' && (
        <>
          <NumberSlider
            label={t('cover.shrink.label')}
            inputLabel={t('cover.shrink.input')}
            value={shrink}
            min={0}
            max={1}
            step={0.01}
            digits={2}
            onChange={(v) => {
              stopSweep();
              setShrink(v);
            }}
          />
          <PlayButton
            playing={shrinking}
            onToggle={() => toggleShrink(shrinking)}
            playLabel={t('cover.shrink.play')}
            pauseLabel={t('cover.shrink.pause')}
          />
          <p className="hint">{t('cover.shrink.hint')}</p>
          <p className="hint">{t('cover.shrink.playHint')}</p>
        </>
      )}
      <fieldset className="cover-presets">
        <legend className="control-label">{t('cover.preset.legend')}</legend>
        <div className="button-row wrap">
          {PRESETS.map((p) => (
            <button
              key={p.id}
              type="button"
              onClick={() => {
                patchChoices({ phi: p.phi, n: Z_AXIS });
                coverState.patch(p.slice);
              }}
            >
              {t(p.label)}
            </button>
          ))}
        </div>
      </fieldset>
      <CommonControls traces={false} />
      <ToggleList
        items={[
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
        ]}
      />
    </>
  );
}
