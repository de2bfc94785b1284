import { useEffect, useState } from 'react';
import { PlayButton } from '../../components/PlayButton';
import { useT } from '../../components/useT';
import { FRAME_STEP_COUNT } from '../../quaternion';
import { useStore } from '../../state/store';
import { goToStep, targetOf } from './model';
import { useFrameStep } from './state';

/** While the turns play, the pause between one turn and the next (a turn takes about 1 s). */
const PAUSE_MS = 1600;

/**
 * Step back, step forward and play through the three turns, with a live status line. Plain
 * buttons, so Tab, Enter and Space work; the play pauses between turns so each can be watched.
 */
export function FramesStepper() {
  const t = useT();
  const step = useFrameStep();
  const target = targetOf(useStore((s) => s.frame));
  const locked = useStore((s) => s.locked);
  const [playing, setPlaying] = useState(false);

  useEffect(() => {
    if (!playing) return;
    if (step >= FRAME_STEP_COUNT) {
      setPlaying(false);
      return;
    }
    const timer = setTimeout(() => goToStep(step + 1), PAUSE_MS);
    return () => clearTimeout(timer);
  }, [playing, step]);

  const togglePlay = () => {
    if (playing) return setPlaying(false);
    goToStep(step >= FRAME_STEP_COUNT ? 0 : step + 1);
    setPlaying(true);
  };

  const status =
    step === 0
      ? t('frames.status.world')
      : step === FRAME_STEP_COUNT
        ? t('frames.status.done', { target: t(target === 'q' ? 'frame.q' : 'frame.p') })
        : t('frames.status.partial', {
            k: step,
            target: t(target === 'q' ? 'frames.toQ' : 'frames.toP'),
          });

  return (
    <fieldset className="frames-stepper" disabled={locked}>
      <legend className="control-label">{t('frames.stepper')}</legend>
      <div className="button-row wrap">
        {/* aria-disabled rather than disabled: the focus stays on the button at either end. */}
        <button type="button" aria-disabled={step === 0} onClick={() => goToStep(step - 1)}>
          <span aria-hidden="true">◀ </span>
          {t('frames.stepBack')}
        </button>
        <button
          type="button"
          aria-disabled={step === FRAME_STEP_COUNT}
          onClick={() => goToStep(step + 1)}
        >
          {t('frames.stepForward')}
          <span aria-hidden="true"> ▶</span>
        </button>
        <PlayButton
          playing={playing}
          onToggle={togglePlay}
          playLabel={t('frames.playTurns')}
          pauseLabel={t('frames.pauseTurns')}
        />
        <p className="frames-status" role="status" data-testid="frames-status">
          {status}
        </p>
      </div>
    </fieldset>
  );
}
