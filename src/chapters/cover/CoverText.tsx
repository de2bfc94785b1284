import { useState } from 'react';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { circleFormulas, loopFormulas, matrixFormulas } from './formulas';
import { coverView } from './model';
import { coverState } from './state';

/** What to try, a prediction to check, what to notice and why; the ball and the belt; the live formulas. */
export function CoverText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const slice = coverState.useLive((s) => s);
  const v = coverView(d, phi, slice);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('cover.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('cover.predict')} />
        </p>
        {revealed ? (
          <p className="answer" role="status">
            <Prose text={t('cover.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('cover.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('cover.notice')} />
      </p>
      <div className="cover-formulas">
        {circleFormulas(d, v).map((f) => (
          <Formula key={f.id} tex={f.tex} cite={f.cite} display />
        ))}
        {matrixFormulas(v).map((f) => (
          <Formula key={f.id} tex={f.tex} display />
        ))}
      </div>
      <p>
        <Prose text={t('cover.why')} />
      </p>
      <p>
        <Prose text={t('cover.ball')} />
      </p>
      <p>
        <Prose text={t('cover.belt')} />
      </p>
      <div className="cover-formulas">
        {loopFormulas(v).map((f) => (
          <Formula key={f.id} tex={f.tex} display />
        ))}
      </div>
      {slice.half && (
        <p className="degenerate">
          <Prose text={t('cover.halfNote')} />
        </p>
      )}
    </div>
  );
}
