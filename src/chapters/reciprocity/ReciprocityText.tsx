import { useState } from 'react';
import {
  leftActionTex,
  leftInvariantTex,
  rightActionTex,
  rightInvariantTex,
} from '../../components/actionTex';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { leftActionTerms, rightActionTerms } from '../../quaternion';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';

/** What to try, a predict-then-reveal prompt, what to notice, why, and both readings live. */
export function ReciprocityText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const d = useLiveState(selectDerived);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('reciprocity.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('reciprocity.predict')} />
        </p>
        {revealed ? (
          <p className="answer">
            <Prose text={t('reciprocity.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('reciprocity.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('reciprocity.notice')} />
      </p>
      <p>
        <Prose text={t('reciprocity.why')} />
      </p>
      <div className="reciprocity-formulas" data-testid="reciprocity-formulas">
        <h3>{t('reciprocity.formulas')}</h3>
        <Formula tex={leftActionTex(leftActionTerms(d))} display cite="6.19" />
        <Formula tex={leftInvariantTex(d)} display />
        <Formula tex={rightActionTex(rightActionTerms(d))} display cite="6.20" />
        <Formula tex={rightInvariantTex(d)} display />
      </div>
    </div>
  );
}
