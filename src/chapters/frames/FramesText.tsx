import { useState } from 'react';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { TEX_KEEPS_PRODUCT } from './formulas';

/** What to try, what to notice and why; with a predict-then-reveal prompt. */
export function FramesText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation frames-text">
      <p>
        <Prose text={t('frames.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('frames.predict')} />
        </p>
        {revealed ? (
          <p className="answer">
            <Prose text={t('frames.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('frames.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('frames.notice')} />
      </p>
      <p>{t('frames.keepsProduct')}:</p>
      <Formula tex={TEX_KEEPS_PRODUCT} display cite="6.15" />
      <p>
        <Prose text={t('frames.why')} />
      </p>
    </div>
  );
}
