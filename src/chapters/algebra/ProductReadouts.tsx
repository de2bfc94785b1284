import { Formula } from '../../components/Formula';
import { Prose } from '../../components/Prose';
import { jplProduct, QuatReadout } from '../../components/QuatReadout';
import { texColor, texNumber } from '../../components/tex';
import { useT } from '../../components/useT';
import { vectorPart } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { useStore } from '../../state/store';
import { ALGEBRA_COLORS as C } from './colors';
import { texSigned, texTerm } from './formulas';
import { termsOf } from './model';
import { ScalarLine } from './ScalarLine';

const GENERAL = String.raw`uv = u_0v_0 - (\vec u, \vec v) + u_0\vec v + v_0\vec u + [\vec u, \vec v]`;

/**
 * (5.2) in JPL's product: u ⊗ v is Hamilton's vu, so its cross term is −[u, v]; the numbers
 * shown, Hamilton's uv, are JPL's v ⊗ u, with +[u, v].
 */
const GENERAL_JPL = String.raw`\begin{aligned} u \otimes v &= u_0v_0 - (\vec u, \vec v) + u_0\vec v + v_0\vec u - [\vec u, \vec v] \\ v \otimes u &= u_0v_0 - (\vec u, \vec v) + u_0\vec v + v_0\vec u + [\vec u, \vec v] \end{aligned}`;

/**
 * (5.2) with u = q and v = p: the scalar terms, the vector terms, and their sums. The numbers
 * are Hamilton's uv in either convention; under JPL's product they are named v ⊗ u.
 */
export function ProductReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const jpl = useStore((s) => s.product === 'jpl');
  const terms = termsOf(d);
  const red = (s: string) => texColor(PALETTE.product, s);
  const uv = jpl ? 'v \\otimes u' : 'uv';
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('algebra.readout.u')} value={d.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('algebra.readout.v')} value={d.p} color={PALETTE.p} />
        <QuatReadout
          id="qp"
          name={t('algebra.readout.uv')}
          jplName={t('algebra.readout.uvJpl', { product: jplProduct('u', 'v') })}
          value={terms.sum}
          color={PALETTE.product}
        />
      </dl>
      {jpl && (
        <p className="hint" data-testid="algebra-jpl-note">
          <Prose text={t('algebra.jplNote')} />
        </p>
      )}
      <div className="algebra-formulas">
        <Formula display cite="5.2" tex={jpl ? GENERAL_JPL : GENERAL} />
        <p className="hint">{t('algebra.scalarTerms')}</p>
        <Formula
          display
          tex={`(${uv})_0 = ${texSigned(terms.u0v0, C.u0v)} + ${texSigned(terms.minusDot, C.minusDot)} = ${red(texNumber(terms.sum.w))}`}
        />
        <ScalarLine u0v0={terms.u0v0} minusDot={terms.minusDot} />
        <p className="hint">{t('algebra.vectorTerms')}</p>
        <Formula
          display
          tex={`\\begin{aligned}\\operatorname{vec}(${uv}) &= ${texTerm(terms.u0v, C.u0v)} \\\\ &\\quad + ${texTerm(terms.v0u, C.v0u)} \\\\ &\\quad + ${texTerm(terms.cross, C.cross)} \\\\ &= ${texTerm(vectorPart(terms.sum), PALETTE.product)}\\end{aligned}`}
        />
      </div>
    </>
  );
}
