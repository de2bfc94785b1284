import { useState } from 'react';
import { useT } from '../../components/useT';

/** What to try, what to notice and why; with a predict-then-reveal prompt. */
export function ExampleText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation">
      <p>{t('example.try')}</p>
      <div className="predict">
        <p>{t('example.predict')}</p>
        {revealed ? (
          <p className="answer">{t('example.answer')}</p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('example.reveal')}
          </button>
        )}
      </div>
      <p>{t('example.notice')}</p>
      <p>{t('example.why')}</p>
    </div>
  );
}
