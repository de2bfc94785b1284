import { useState } from 'react';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { useLiveState } from '../../state/live';
import { slerpFormulas } from './formulas';
import { slerpModel, slerpNow, timeOf } from './model';
import { useSlerp } from './state';

/** What to try, a prediction to check, what to notice and why; the libraries; the live formulas. */
export function SlerpText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const slice = useSlerp((s) => s);
  const time = useLiveState((s) => timeOf(s.phi));
  const model = slerpModel(slice);
  const now = slerpNow(model, time);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('slerp.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('slerp.predict')} />
        </p>
        {revealed ? (
          <p className="answer" role="status">
            <Prose text={t('slerp.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('slerp.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('slerp.notice')} />
      </p>
      <div className="slerp-formulas">
        {slerpFormulas(model, now, {
          perUnit: t('slerp.formula.perUnit'),
          long: t('slerp.formula.long'),
        }).map((f) => (
          <Formula key={f.id} tex={f.tex} display />
        ))}
      </div>
      <p>
        <Prose text={t('slerp.sign')} />
      </p>
      <p>
        <Prose text={t('slerp.sphereView')} />
      </p>
      <p>
        <Prose text={t('slerp.libraries')} />
      </p>
      <p>
        <Prose text={t('slerp.nlerp')} />
      </p>
      <p>
        <Prose text={t('slerp.euler')} />
      </p>
    </div>
  );
}
