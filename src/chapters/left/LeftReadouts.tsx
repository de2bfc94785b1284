import { CopyAsCode } from '../../components/CopyAsCode';
import { formatAngle, formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { QuatReadout } from '../../components/QuatReadout';
import { productOperation } from '../../components/snippetOperations';
import { useT } from '../../components/useT';
import { leftDegeneracy } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';

/** q, p and qp, and the two distances whose equality is the cylinder invariant. */
export function LeftReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const degenerate = leftDegeneracy(d);
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('readout.q')} value={d.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('readout.p')} value={d.p} color={PALETTE.p} />
        <QuatReadout id="qp" name={t('readout.qp')} value={d.qp} color={PALETTE.product} />
      </dl>
      <p className="hint" data-testid="action-angles">
        {t('readout.turnLeft', { phi: formatAngle(phi) })}
      </p>
      <dl className="invariant" aria-describedby="left-invariant-note">
        <div className="readout" data-testid="readout-radius" data-value={d.leftCylinder.radius}>
          <dt>
            <Prose text={t('readout.radius')} />
          </dt>
          <dd className="mono">{formatNumber(d.leftCylinder.radius)}</dd>
        </div>
        <div className="readout" data-testid="readout-distance" data-value={d.qpDistanceToN}>
          <dt>{t('readout.distance')}</dt>
          <dd className="mono">{formatNumber(d.qpDistanceToN)}</dd>
        </div>
      </dl>
      <p id="left-invariant-note" className="hint">
        {t('readout.invariant')}
      </p>
      {degenerate !== 'none' && (
        <p className="degenerate" role="note">
          <Prose
            text={t(degenerate === 'pIsScalar' ? 'left.degenerateScalar' : 'left.degenerateRadius')}
          />
        </p>
      )}
      <CopyAsCode op={productOperation(d)} what="code.what.qp" />
    </>
  );
}
