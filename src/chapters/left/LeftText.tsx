import { useState } from 'react';
import { Formula } from '../../components/Formula';
import { useT } from '../../components/useT';
import { dot, vectorPart } from '../../quaternion';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { leftActionTex, leftFrameTex, leftInvariantTex } from './leftTex';

/** What to try, what to notice and why, with the live formulas and a predict-then-reveal prompt. */
export function LeftText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const d = useLiveState(selectDerived);
  // φ of the same moment as `d` (which may lag while playing): q = cos φ + n sin φ.
  const phi = Math.atan2(dot(vectorPart(d.q), d.n), d.q.w);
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
      <div>
        <Formula tex={leftActionTex(d, phi)} display cite="5.2" />
        <Formula tex={leftInvariantTex(d)} display />
      </div>
      <p>{t('left.why')}</p>
      <p>{t('left.frame')}</p>
      {leftFrameTex(d, phi).map((f) => (
        <Formula key={f.cite} tex={f.tex} display cite={f.cite} />
      ))}
    </div>
  );
}
