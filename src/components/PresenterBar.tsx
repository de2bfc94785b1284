import { nextStep, previousStep, setPresenting, shownStep, usePresenter } from '../state/presenter';
import { useStore } from '../state/store';
import { useT } from './useT';
import './PresenterBar.css';

/** In presenter mode: where we are in the lecture sequence, and buttons to move or leave. */
export function PresenterBar() {
  const t = useT();
  const { active, index } = usePresenter();
  const sequence = useStore((s) => s.sequence);
  const steps = sequence.length;
  if (!active) return null;
  const step = shownStep(sequence, index);
  return (
    <div className="presenter-bar" role="toolbar" aria-label={t('present.toolbar')}>
      {step && (step.title || step.note) && (
        <div className="presenter-step">
          {step.title && <strong className="presenter-step-title">{step.title}</strong>}
          {step.note && <p className="presenter-step-note">{step.note}</p>}
        </div>
      )}
      {steps > 0 && (
        <>
          <button type="button" onClick={previousStep} disabled={index <= 0}>
            ← {t('present.previous')}
          </button>
          <span role="status">
            {t('present.position', { step: Math.max(index + 1, 0), count: steps })}
          </span>
          <button type="button" onClick={nextStep} disabled={index >= steps - 1}>
            {t('present.next')} →
          </button>
        </>
      )}
      <button type="button" onClick={() => setPresenting(false)}>
        {t('present.exit')}
      </button>
    </div>
  );
}
