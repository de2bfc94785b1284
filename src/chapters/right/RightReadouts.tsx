import { CopyAsCode } from '../../components/CopyAsCode';
import { formatAngle, formatDegrees, formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { QuatReadout } from '../../components/QuatReadout';
import { productOperation } from '../../components/snippetOperations';
import { useT } from '../../components/useT';
import { rightDegeneracy } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { rightFrameForm } from './model';

/** q, p and qp; the two distances whose equality is the cylinder invariant; the turn, −θ. */
export function RightReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const theta = useLiveState((s) => s.theta);
  const { turn } = rightFrameForm(d);
  const degenerate = rightDegeneracy(d);
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('readout.q')} value={d.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('readout.p')} value={d.p} color={PALETTE.p} />
        <QuatReadout id="qp" name={t('readout.qp')} value={d.qp} color={PALETTE.product} />
      </dl>
      <p className="hint" data-testid="action-angles">
        {t('readout.turnRight', { theta: formatAngle(theta), minusTheta: formatAngle(-theta) })}
      </p>
      <dl className="invariant" aria-describedby="right-invariant-note">
        <div className="readout" data-testid="readout-radius" data-value={d.rightCylinder.radius}>
          <dt>
            <Prose text={t('right.radius')} />
          </dt>
          <dd className="mono">{formatNumber(d.rightCylinder.radius)}</dd>
        </div>
        <div className="readout" data-testid="readout-distance" data-value={d.qpDistanceToM}>
          <dt>{t('right.distance')}</dt>
          <dd className="mono">{formatNumber(d.qpDistanceToM)}</dd>
        </div>
      </dl>
      <p id="right-invariant-note" className="hint">
        {t('right.invariant')}
      </p>
      <dl className="readouts">
        <div className="readout" data-testid="readout-turn" data-value={turn ?? ''}>
          <dt>
            <Prose text={t('right.turn')} />
          </dt>
          <dd className="mono">
            {turn === null ? <Prose text={t('right.turnNone')} /> : formatDegrees(turn)}
          </dd>
        </div>
      </dl>
      {/* With no perpendicular part there is no turn, so no sense of turning to state. */}
      {turn !== null && (
        <p className="hint">{t('right.turnNote', { minusTheta: formatAngle(-theta) })}</p>
      )}
      {degenerate !== 'none' && (
        <p className="degenerate" role="note">
          <Prose
            text={t(degenerate === 'qIsScalar' ? 'right.degenerateQ' : 'right.degenerateRadius')}
          />
        </p>
      )}
      <CopyAsCode op={productOperation(d)} what="code.what.qpRight" />
    </>
  );
}
