import { useState } from 'react';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';

/** What to try, what to notice and why; with a predict-then-reveal prompt. */
export function ExampleText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('example.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('example.predict')} />
        </p>
        {revealed ? (
          <p className="answer">
            <Prose text={t('example.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('example.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('example.notice')} />
      </p>
      <p>
        <Prose text={t('example.why')} />
      </p>
    </div>
  );
}
