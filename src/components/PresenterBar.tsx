import { nextStep, previousStep, setPresenting, usePresenter } from '../state/presenter';
import { useStore } from '../state/store';
import { useT } from './useT';
import './PresenterBar.css';

/** In presenter mode: where we are in the lecture sequence, and buttons to move or leave. */
export function PresenterBar() {
  const t = useT();
  const { active, index } = usePresenter();
  const steps = useStore((s) => s.sequence.length);
  if (!active) return null;
  return (
    <div className="presenter-bar" role="toolbar" aria-label={t('present.toolbar')}>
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
