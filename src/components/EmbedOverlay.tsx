import { nextStep, previousStep, shownStep, usePresenter } from '../state/presenter';
import { setPlaying, useStore } from '../state/store';
import { useT } from './useT';
import './EmbedOverlay.css';

const SYMBOL = { phi: 'φ', theta: 'θ' } as const;

/**
 * Over an embedded figure: play/pause when the controls are hidden (a locked figure still plays:
 * the lock freezes the parameters, not the time), and for a lecture "◀ k / n ▶". The buttons
 * show while the pointer is over the figure or the overlay has focus; the step stays readable.
 */
export function EmbedOverlay({ mainAngle }: { readonly mainAngle: 'phi' | 'theta' }) {
  const t = useT();
  const embed = useStore((s) => s.embed);
  const figureOnly = useStore((s) => !s.embedControls);
  const playing = useStore((s) => s.playing[mainAngle]);
  const steps = useStore((s) => s.sequence.length);
  const index = usePresenter((s) => s.index);
  const title = useStore((s) => shownStep(s.sequence, index)?.title ?? '');
  if (!embed || (!figureOnly && steps === 0)) return null;
  const name = SYMBOL[mainAngle];
  return (
    <div className="embed-overlay" role="toolbar" aria-label={t('embed.toolbar')}>
      {figureOnly && (
        <button type="button" onClick={() => setPlaying(mainAngle, !playing)}>
          {playing ? `❚❚ ${t('control.pause', { name })}` : `▶ ${t('control.play', { name })}`}
        </button>
      )}
      {steps > 0 && (
        <span className="embed-steps">
          <button
            type="button"
            onClick={previousStep}
            disabled={index <= 0}
            aria-label={t('present.previous')}
          >
            ◀
          </button>
          <span
            className="embed-position"
            role="status"
            aria-label={t('present.position', { step: index + 1, count: steps })}
          >
            {index + 1} / {steps}
          </span>
          {title && <span className="embed-step-title">{title}</span>}
          <button
            type="button"
            onClick={nextStep}
            disabled={index >= steps - 1}
            aria-label={t('present.next')}
          >
            ▶
          </button>
        </span>
      )}
    </div>
  );
}
