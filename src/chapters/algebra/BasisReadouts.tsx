import { Formula } from '../../components/Formula';
import { formatDegrees, formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { formatSci, texSci } from '../../components/scientificNotation';
import { useT } from '../../components/useT';
import { ROTATED_BASIS, vectorPart } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { useStore } from '../../state/store';
import { ALGEBRA_COLORS as C } from './colors';
import { texImaginary } from './formulas';
import { ARTICLE_CHECK, BASIS_ROTATION, turnedBasis } from './model';
import { useAlgebra } from './state';

/**
 * The article's i′, j′, k′, the live check i′j′ = k′ (4.1.10), and the rotation behind them.
 * Under JPL's product the same numbers, Hamilton's i′j′, are named j′ ⊗ i′ (JPL's i′ ⊗ j′ is −k′).
 */
export function BasisReadouts() {
  const t = useT();
  const jpl = useStore((s) => s.product === 'jpl');
  const ij = jpl ? String.raw`j' \otimes i'` : "i'j'";
  const turn = useAlgebra((s) => s.turn);
  const turned = turnedBasis(turn);
  const turnedVars = { percent: Math.round(turn * 100), distance: formatSci(turned.distance) };
  const { i, j, k } = ROTATED_BASIS;
  return (
    <div className="algebra-formulas">
      <Formula display cite="4.1.7" tex={`i' = ${texImaginary(i, C.iPrime, 7)}`} />
      <Formula display cite="4.1.8" tex={`j' = ${texImaginary(j, C.jPrime, 6)}`} />
      <Formula display cite="4.1.9" tex={`k' = ${texImaginary(k, C.kPrime, 6)}`} />
      <Formula
        display
        cite="4.1.10"
        tex={`${ij} = ${texImaginary(vectorPart(ARTICLE_CHECK.product), PALETTE.product, 6)}`}
      />
      <p
        className="algebra-check"
        data-testid="algebra-basis-distance"
        data-value={ARTICLE_CHECK.distance}
      >
        {jpl ? <Prose text={t('algebra.basis.distanceJpl')} /> : t('algebra.basis.distance')}{' '}
        <Formula tex={`|${ij} - k'| = ${texSci(ARTICLE_CHECK.distance)}`} />
      </p>
      <p className="hint">{t('algebra.basis.rounding')}</p>
      <p>
        {t('algebra.basis.rotation', {
          angle: formatDegrees(BASIS_ROTATION.angle),
          axis: `(${[BASIS_ROTATION.axis.x, BASIS_ROTATION.axis.y, BASIS_ROTATION.axis.z].map((c) => formatNumber(c, 3)).join(', ')})`,
        })}
      </p>
      <p className="hint" data-testid="algebra-turned-distance" data-value={turned.distance}>
        {jpl ? (
          <Prose text={t('algebra.basis.turnedJpl', turnedVars)} />
        ) : (
          t('algebra.basis.turned', turnedVars)
        )}
      </p>
    </div>
  );
}
