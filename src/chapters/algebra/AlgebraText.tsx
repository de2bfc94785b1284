import { useState } from 'react';
import { useT } from '../../components/useT';

/** What to try, what to notice and why; with a predict-then-reveal prompt. */
export function AlgebraText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation">
      <p>{t('algebra.try')}</p>
      <div className="predict">
        <p>{t('algebra.predict')}</p>
        {revealed ? (
          <p className="answer">{t('algebra.answer')}</p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('algebra.reveal')}
          </button>
        )}
      </div>
      <p>{t('algebra.notice')}</p>
      <p>{t('algebra.why')}</p>
    </div>
  );
}
