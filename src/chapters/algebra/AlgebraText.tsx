import { useState } from 'react';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { useStore } from '../../state/store';

/**
 * What to try, what to notice and why; with a predict-then-reveal prompt. Under JPL's product
 * a last paragraph says how its table changes the formula.
 */
export function AlgebraText() {
  const t = useT();
  const jpl = useStore((s) => s.product === 'jpl');
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('algebra.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('algebra.predict')} />
        </p>
        {revealed ? (
          <p className="answer">
            <Prose text={t('algebra.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('algebra.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('algebra.notice')} />
      </p>
      <p>
        <Prose text={t('algebra.why')} />
      </p>
      {jpl && (
        <p>
          <Prose text={t('algebra.whyJpl')} />
        </p>
      )}
    </div>
  );
}
