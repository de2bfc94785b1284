import { useState } from 'react';
import { useT } from '../../components/useT';

/** What to try, what to notice and why; with a predict-then-reveal prompt. */
export function MatricesText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation">
      <p>{t('matrices.try')}</p>
      <div className="predict">
        <p>{t('matrices.predict')}</p>
        {revealed ? (
          <p className="answer">{t('matrices.answer')}</p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('matrices.reveal')}
          </button>
        )}
      </div>
      <p>{t('matrices.notice')}</p>
      <p>{t('matrices.why')}</p>
    </div>
  );
}
