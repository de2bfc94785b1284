import { Formula } from '../../components/Formula';
import { formatNumber } from '../../components/format';
import { formatSci } from '../../components/scientificNotation';
import { texColor, texNumber, texQuat } from '../../components/tex';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { useStore } from '../../state/store';
import { inverseCheck } from './model';
import { useAlgebra } from './state';

/**
 * (5.3)–(5.6) for a = s·q: the conjugate, the norm, the inverse, and a a⁻¹ = 1. They hold in
 * either order of the factors, so in JPL's product too, where they are written with ⊗.
 */
export function InverseReadouts() {
  const t = useT();
  const times = useStore((st) => (st.product === 'jpl' ? ' \\otimes ' : '\\,'));
  const d = useLiveState(selectDerived);
  const s = useAlgebra((st) => st.scale);
  const { a, conjugate, normSquared, inverse, product, miss } = inverseCheck(d.q, s);
  const green = (tex: string) => texColor(PALETTE.q, tex);
  return (
    <section className="algebra-inverse" aria-labelledby="algebra-inverse-title">
      <h3 id="algebra-inverse-title">{t('algebra.inverse.title')}</h3>
      <p className="hint">{t('algebra.inverse.intro', { s: formatNumber(s, 2) })}</p>
      <div className="algebra-formulas">
        <Formula display tex={`a = ${green(texQuat(a))}`} />
        <Formula display cite="5.3" tex={`\\bar a = ${green(texQuat(conjugate))}`} />
        <Formula
          display
          cite="5.4"
          tex={`a${times}\\bar a = |a|^2 = ${green(texNumber(normSquared))}`}
        />
        <Formula
          display
          cite="5.5"
          tex={`\\begin{aligned} a^{-1} &= \\bar a / |a|^2 \\\\ &= ${green(texQuat(inverse))} \\end{aligned}`}
        />
        <Formula
          display
          cite="5.6"
          tex={`\\begin{aligned} a${times}a^{-1} &= 1 \\\\ &= ${texColor(PALETTE.product, texQuat(product))} \\end{aligned}`}
        />
      </div>
      <p className="algebra-check" data-testid="algebra-inverse-check" data-value={miss}>
        {t('algebra.inverse.check', { miss: formatSci(miss) })}
      </p>
    </section>
  );
}
