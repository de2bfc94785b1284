import { useState } from 'react';
import { useT } from '../../components/useT';

/** What to try, what to notice and why; with a predict-then-reveal prompt. */
export function ComplexText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation">
      <p>{t('complex.try')}</p>
      <div className="predict">
        <p>{t('complex.predict')}</p>
        {revealed ? (
          <p className="answer">{t('complex.answer')}</p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('complex.reveal')}
          </button>
        )}
      </div>
      <p>{t('complex.notice')}</p>
      <p>{t('complex.why')}</p>
      <p>{t('complex.bridge')}</p>
    </div>
  );
}
