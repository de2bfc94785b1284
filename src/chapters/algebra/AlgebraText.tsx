import { useState } from 'react';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';

/** What to try, what to notice and why; with a predict-then-reveal prompt. */
export function AlgebraText() {
  const t = useT();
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
    </div>
  );
}
