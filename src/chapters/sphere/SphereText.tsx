import { useState } from 'react';
import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { orbitFormula, planesFormula, projectionFormulas } from './formulas';
import { fieldView, sphereView } from './model';
import { spherePlanes } from './planes';
import { fieldOf } from './state';

/** What to try, a prediction to check, what to notice and why; the live formulas; the edge cases. */
export function SphereText() {
  const t = useT();
  const [revealed, setRevealed] = useState(false);
  const s = useLiveState();
  const d = selectDerived(s);
  const v = sphereView(d);
  const { count, side } = fieldOf(s);
  const field = fieldView(d, side, count);
  return (
    <div className="explanation sphere-text">
      <p>
        <Prose text={t('sphere.try')} />
      </p>
      <div className="predict">
        <p>
          <Prose text={t('sphere.predict')} />
        </p>
        {revealed ? (
          <p className="answer" role="status">
            <Prose text={t('sphere.answer')} />
          </p>
        ) : (
          <button type="button" onClick={() => setRevealed(true)}>
            {t('sphere.reveal')}
          </button>
        )}
      </div>
      <p>
        <Prose text={t('sphere.notice')} />
      </p>
      <p>
        <Prose text={t('sphere.why')} />
      </p>
      <p>
        <Prose text={t('sphere.planes')} />
      </p>
      <div className="sphere-formulas">
        {projectionFormulas(d, v, s.phi, { tan: t('sphere.formula.tan') }).map((f) => (
          <Formula key={f.id} tex={f.tex} display />
        ))}
        <Formula
          tex={orbitFormula(v, {
            circle: t('sphere.formula.circle'),
            line: t('sphere.formula.line'),
          })}
          display
        />
        <Formula tex={planesFormula(spherePlanes(d, side), s.phi)} display />
      </div>
      {v.p === null && (
        <p className="degenerate" role="note">
          <Prose text={t('sphere.degenerate.pMinusOne')} />
        </p>
      )}
      {v.q === null && (
        <p className="degenerate" role="note">
          <Prose text={t('sphere.degenerate.qMinusOne')} />
        </p>
      )}
      {v.orbit.shape.kind === 'line' && v.p !== null && (
        <p className="degenerate" role="note">
          <Prose text={t('sphere.degenerate.line')} />
        </p>
      )}
      {field.collapsed && count > 0 && (
        <p className="degenerate" role="note">
          <Prose text={t('sphere.degenerate.parallel')} />
        </p>
      )}
    </div>
  );
}
