import { useState } from 'react';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { useStore } from '../../state/store';

/**
 * What to try, what to notice and why; with a predict-then-reveal prompt. What to notice names
 * the column of the 4×4 form that is q itself, which moves to the end w-last.
 */
export function MatricesText() {
  const t = useT();
  const wLast = useStore((s) => s.order === 'xyzw');
  const [revealed, setRevealed] = useState(false);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('matrices.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('matrices.predict')} />
        </p>
        {revealed ? (
          <p className="answer">
            <Prose text={t('matrices.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('matrices.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t(wLast ? 'matrices.noticeWLast' : 'matrices.notice')} />
      </p>
      <p>
        <Prose text={t('matrices.why')} />
      </p>
    </div>
  );
}
