import { useState } from 'react';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';

/** What to try, what to notice and why; with a predict-then-reveal prompt. */
export function ComplexText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('complex.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('complex.predict')} />
        </p>
        {revealed ? (
          <p className="answer">
            <Prose text={t('complex.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('complex.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('complex.notice')} />
      </p>
      <p>
        <Prose text={t('complex.why')} />
      </p>
      <p>
        <Prose text={t('complex.bridge')} />
      </p>
    </div>
  );
}
