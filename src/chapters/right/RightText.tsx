import { useState } from 'react';
import { rightActionTex, rightInvariantTex } from '../../components/actionTex';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { ZeroPartNote } from '../../components/ZeroPartNote';
import { rightActionTerms } from '../../quaternion';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { pInPFrameTex, qInPFrameTex, qpInPFrameTex, rightTurnTex, signFlipTex } from './formulas';
import { rightFrameForm } from './model';

/** What to try, a predict-then-reveal prompt, what to notice, why, and the live formulas. */
export function RightText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const d = useLiveState(selectDerived);
  const form = rightFrameForm(d);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('right.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('right.predict')} />
        </p>
        {revealed ? (
          <p className="answer">
            <Prose text={t('right.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('right.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('right.notice')} />
      </p>
      <p>
        <Prose text={t('right.why')} />
      </p>
      <p className="hint">
        <Prose text={t('right.articleSign')} />
      </p>
      <div className="right-formulas" data-testid="right-formulas">
        <h3>{t('right.formulas')}</h3>
        <Formula tex={rightActionTex(rightActionTerms(d))} display cite="6.20" />
        <Formula tex={rightInvariantTex(d)} display />
        <Formula tex={rightTurnTex(form)} display />
        <p>
          <Prose text={t('right.frameIntro')} />
        </p>
        <Formula tex={qInPFrameTex(form)} display cite="6.21" />
        <Formula tex={pInPFrameTex(form)} display cite="6.22" />
        <Formula tex={qpInPFrameTex(form)} display cite="6.23" />
        {form.q03Angle === null && <ZeroPartNote name="q" />}
        <p>
          <Prose text={t('right.signNote')} />
        </p>
        <Formula tex={signFlipTex(form)} display />
      </div>
    </div>
  );
}
