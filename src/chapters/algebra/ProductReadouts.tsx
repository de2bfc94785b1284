import { Formula } from '../../components/Formula';
import { QuatReadout } from '../../components/QuatReadout';
import { texColor, texNumber } from '../../components/tex';
import { useT } from '../../components/useT';
import { vectorPart } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { ALGEBRA_COLORS as C } from './colors';
import { texSigned, texTerm } from './formulas';
import { termsOf } from './model';
import { ScalarLine } from './ScalarLine';

const GENERAL = String.raw`uv = u_0v_0 - (\vec u, \vec v) + u_0\vec v + v_0\vec u + [\vec u, \vec v]`;

/** (5.2) with u = q and v = p: the scalar terms, the vector terms, and their sums. */
export function ProductReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const terms = termsOf(d);
  const red = (s: string) => texColor(PALETTE.product, s);
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('algebra.readout.u')} value={d.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('algebra.readout.v')} value={d.p} color={PALETTE.p} />
        <QuatReadout
          id="qp"
          name={t('algebra.readout.uv')}
          value={terms.sum}
          color={PALETTE.product}
        />
      </dl>
      <div className="algebra-formulas">
        <Formula display cite="5.2" tex={GENERAL} />
        <p className="hint">{t('algebra.scalarTerms')}</p>
        <Formula
          display
          tex={`(uv)_0 = ${texSigned(terms.u0v0, C.u0v)} + ${texSigned(terms.minusDot, C.minusDot)} = ${red(texNumber(terms.sum.w))}`}
        />
        <ScalarLine u0v0={terms.u0v0} minusDot={terms.minusDot} />
        <p className="hint">{t('algebra.vectorTerms')}</p>
        <Formula
          display
          tex={`\\begin{aligned}\\operatorname{vec}(uv) &= ${texTerm(terms.u0v, C.u0v)} \\\\ &\\quad + ${texTerm(terms.v0u, C.v0u)} \\\\ &\\quad + ${texTerm(terms.cross, C.cross)} \\\\ &= ${texTerm(vectorPart(terms.sum), PALETTE.product)}\\end{aligned}`}
        />
      </div>
    </>
  );
}
