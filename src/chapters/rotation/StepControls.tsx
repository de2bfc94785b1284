import { useT } from '../../components/useT';
import { useStore } from '../../state/store';
import { asConjStep, type ConjStep } from './model';
import { setConjStep, useConjStep } from './state';

const STEP_LABELS = {
  0: 'rotation.steps.direct',
  1: 'rotation.steps.one',
  2: 'rotation.steps.two',
} as const;

const STATUS = {
  0: 'rotation.steps.status0',
  1: 'rotation.steps.status1',
  2: 'rotation.steps.status2',
} as const;

const STEPS: readonly ConjStep[] = [0, 1, 2];

/**
 * q p q⁻¹ at once, or as p → p q⁻¹ → q (p q⁻¹): one button per stage (pressed = shown), and
 * back/next buttons. Plain buttons, so Tab, Enter and Space work; the status line is live. In
 * the passive sense the frame turns at once, and a line says so instead.
 */
export function StepControls() {
  const t = useT();
  const step = asConjStep(useConjStep());
  const passive = useStore((s) => s.sense === 'passive');
  if (passive) {
    return (
      <p className="hint" data-testid="rotation-steps-passive">
        {t('rotation.passive.steps')}
      </p>
    );
  }
  return (
    <fieldset className="rotation-steps">
      <legend className="control-label">{t('rotation.steps.legend')}</legend>
      <div className="button-row wrap">
        {STEPS.map((k) => (
          <button key={k} type="button" aria-pressed={k === step} onClick={() => setConjStep(k)}>
            {t(STEP_LABELS[k])}
          </button>
        ))}
      </div>
      <div className="button-row">
        {/* aria-disabled rather than disabled: the focus stays on the button at either end. */}
        <button type="button" aria-disabled={step === 0} onClick={() => setConjStep(step - 1)}>
          <span aria-hidden="true">◀ </span>
          {t('rotation.steps.back')}
        </button>
        <button type="button" aria-disabled={step === 2} onClick={() => setConjStep(step + 1)}>
          {t('rotation.steps.next')}
          <span aria-hidden="true"> ▶</span>
        </button>
      </div>
      <p className="hint" role="status" data-testid="rotation-step-status">
        {t(STATUS[step])}
      </p>
    </fieldset>
  );
}
