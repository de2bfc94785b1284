import { useState } from 'react';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { TEX_LAW, TEX_SPLIT, texPolarForm, texTurns } from './formulas';
import { planesView } from './model';

/** What to try, what to notice and why, with live formulas and a predict-then-reveal prompt. */
export function PlanesText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const s = useLiveState();
  const view = planesView(selectDerived(s), s);
  return (
    <div className="explanation planes-text">
      <p>
        <Prose text={t('planes.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('planes.predict')} />
        </p>
        {revealed ? (
          <p className="answer">
            <Prose text={t('planes.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('planes.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('planes.split')} />
      </p>
      <Formula tex={TEX_SPLIT} display cite="6.7" />
      <Formula tex={texPolarForm(view, 'p')} display cite="6.8" />
      <Formula tex={texPolarForm(view, 'qp')} display />
      <p>
        <Prose text={t('planes.notice')} />
      </p>
      <h3 className="planes-heading">{t('planes.lawHeading')}</h3>
      <Formula tex={TEX_LAW} display cite="6.18" />
      <Formula tex={texTurns(view)} display />
      <p className="hint">
        <Prose text={t('planes.equivNote')} />
      </p>
      <p>
        <Prose text={t('planes.why')} />
      </p>
      <p className="hint">
        <Prose text={t('planes.signNote')} />
      </p>
    </div>
  );
}
