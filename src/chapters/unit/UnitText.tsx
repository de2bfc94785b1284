import { useState } from 'react';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { negationFormulas, unitFormulas } from './formulas';
import { unitView } from './model';

/** What to try, a prediction to check, what to notice and why; then the live formulas. */
export function UnitText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const v = unitView(d);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('unit.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('unit.predict')} />
        </p>
        {revealed ? (
          <p className="answer" role="status">
            <Prose text={t('unit.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('unit.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('unit.notice')} />
      </p>
      <p>
        <Prose text={t('unit.why')} />
      </p>
      <div className="unit-formulas">
        {unitFormulas(d, v, phi).map((f) => (
          <Formula key={f.id} tex={f.tex} cite={f.cite} display />
        ))}
        {!v.ball.axis && (
          <p className="degenerate">
            <Prose text={t('unit.degenerate.noAxis')} />
          </p>
        )}
        <p>
          <Prose text={t('unit.formulas.negation')} />
        </p>
        {negationFormulas(d, v).map((f) => (
          <Formula key={f.id} tex={f.tex} display />
        ))}
      </div>
    </div>
  );
}
