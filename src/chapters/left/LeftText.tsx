import { useState } from 'react';
import { useT } from '../../components/useT';

/** What to try, what to notice and why; with a predict-then-reveal prompt. */
export function LeftText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation">
      <p>{t('left.try')}</p>
      <div className="predict">
        <p>{t('left.predict')}</p>
        {revealed ? (
          <p className="answer">{t('left.answer')}</p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('left.reveal')}
          </button>
        )}
      </div>
      <p>{t('left.notice')}</p>
      <p>{t('left.why')}</p>
    </div>
  );
}
