import { useState } from 'react';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { ZeroPartNote } from '../../components/ZeroPartNote';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { frameFormulas, stepFormulas, worldFormulas } from './formulas';
import { asConjStep, rotationView } from './model';
import { useConjStep } from './state';

/** What to try, a prediction to check, what to notice and why; then the live formulas. */
export function RotationText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const step = asConjStep(useConjStep());
  const view = rotationView(d, phi);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('rotation.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('rotation.predict')} />
        </p>
        {revealed ? (
          <p className="answer" role="status">
            <Prose text={t('rotation.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('rotation.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('rotation.notice')} />
      </p>
      <p>
        <Prose text={t('rotation.why')} />
      </p>
      <div className="rotation-formulas">
        <p>
          <Prose text={t('rotation.formulas.world')} />
        </p>
        {worldFormulas(d, phi).map((f) => (
          <Formula key={f.cite} tex={f.tex} cite={f.cite} display />
        ))}
        <p>
          <Prose text={t('rotation.formulas.frame')} />
        </p>
        {frameFormulas(view, phi).map((f) => (
          <Formula key={f.cite} tex={f.tex} cite={f.cite} display />
        ))}
        {view.frame.theta03 === null && <ZeroPartNote name="p" />}
        {step > 0 && (
          <>
            <p>
              <Prose text={t('rotation.formulas.steps')} />
            </p>
            {stepFormulas(view, phi).map((f) => (
              <Formula key={f.cite} tex={f.tex} cite={f.cite} display />
            ))}
          </>
        )}
      </div>
    </div>
  );
}
