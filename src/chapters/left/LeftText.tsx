import { useState } from 'react';
import { leftActionTex, leftInvariantTex } from '../../components/actionTex';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { leftActionTerms } from '../../quaternion';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { leftFrameTex } from './formulas';

/** What to try, what to notice and why, with the live formulas and a predict-then-reveal prompt. */
export function LeftText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const d = useLiveState(selectDerived);
  // The terms carry φ of the same moment as `d`.
  const terms = leftActionTerms(d);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('left.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('left.predict')} />
        </p>
        {revealed ? (
          <p className="answer">
            <Prose text={t('left.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('left.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('left.notice')} />
      </p>
      <div>
        <Formula tex={leftActionTex(terms)} display cite="5.2" />
        <Formula tex={leftInvariantTex(d)} display />
      </div>
      <p>
        <Prose text={t('left.why')} />
      </p>
      <p className="hint">
        <Prose text={t('left.articleSign')} />
      </p>
      <p>
        <Prose text={t('left.frame')} />
      </p>
      {leftFrameTex(d, terms.phi).map((f) => (
        <Formula key={f.cite} tex={f.tex} display cite={f.cite} />
      ))}
    </div>
  );
}
