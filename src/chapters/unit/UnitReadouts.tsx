import { CopyAsCode } from '../../components/CopyAsCode';
import { formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { QuatReadout } from '../../components/QuatReadout';
import { axisAngleOperation } from '../../components/snippetOperations';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { UNIT_COLORS } from './colors';
import { signText, unitView } from './model';
import { useNegate } from './state';

function plainVec(v: { x: number; y: number; z: number }): string {
  return `(${formatNumber(v.x)}, ${formatNumber(v.y)}, ${formatNumber(v.z)})`;
}

/**
 * q as a point of the ball with its scalar part and axis; then q beside −q: the same rotation
 * (the numbers of both, and their difference) and different products ((−q) p = −qp).
 */
export function UnitReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const negate = useNegate();
  const v = unitView(d);
  const axis = v.ball.axis;
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('readout.q')} value={d.q} color={UNIT_COLORS.q} />
        <div className="readout" data-testid="readout-radius" data-value={v.ball.radius}>
          <dt>
            <Prose text={t('unit.readout.radius')} />
          </dt>
          <dd className="mono">{formatNumber(v.ball.radius)}</dd>
        </div>
        <div
          className="readout"
          data-testid="readout-q0"
          data-value={v.ball.sign * v.ball.scalarSize}
        >
          <dt>
            <Prose text={t('unit.readout.scalar')} />
          </dt>
          <dd className="mono">
            {signText(v.ball.sign)}
            {formatNumber(v.ball.scalarSize)}
          </dd>
        </div>
        <div className="readout" data-testid="readout-axis">
          <dt>
            <Prose text={t('unit.readout.axis')} />
          </dt>
          <dd className="mono">
            {axis ? plainVec(axis) : <Prose text={t('unit.readout.axisUndefined')} />}
          </dd>
        </div>
        <QuatReadout
          id="otherSign"
          name={t('unit.readout.otherSign')}
          value={v.otherSign}
          color={UNIT_COLORS.otherSign}
        />
        {negate && (
          <QuatReadout
            id="negQ"
            name={t('unit.readout.negQ')}
            value={d.negQ}
            color={UNIT_COLORS.negQ}
          />
        )}
      </dl>
      {!axis && (
        <p className="degenerate" role="note">
          <Prose text={t('unit.degenerate.noAxis')} />
        </p>
      )}
      {axis && v.alongN < 0 && (
        <p className="hint">
          <Prose text={t('unit.readout.axisFlipped')} />
        </p>
      )}

      <p className="unit-readout-group">{t('unit.readout.sameRotation')}</p>
      <dl className="readouts">
        <QuatReadout id="p" name={t('readout.p')} value={d.p} color={PALETTE.p} />
        <QuatReadout
          id="conj"
          name={t('unit.label.conj')}
          value={v.conj}
          color={UNIT_COLORS.conj}
        />
        {negate && (
          <>
            <QuatReadout
              id="negConj"
              name={t('unit.label.negConj')}
              value={v.negConj}
              color={UNIT_COLORS.negQ}
            />
            <div
              className="readout unit-check"
              data-testid="readout-conjDifference"
              data-value={v.conjDifference}
            >
              <dt>{t('unit.readout.conjDifference')}</dt>
              <dd className="mono">{formatNumber(v.conjDifference, 12)}</dd>
            </div>
          </>
        )}
      </dl>

      <p className="unit-readout-group">{t('unit.readout.differentProducts')}</p>
      <dl className="readouts">
        <QuatReadout id="qp" name={t('object.qp')} value={d.qp} color={UNIT_COLORS.qp} />
        {negate && (
          <>
            <QuatReadout
              id="negQp"
              name={t('unit.label.negQp')}
              value={d.negQp}
              color={UNIT_COLORS.negQp}
            />
            <div
              className="readout unit-check"
              data-testid="readout-productSum"
              data-value={v.productSum}
            >
              <dt>{t('unit.readout.productSum')}</dt>
              <dd className="mono">{formatNumber(v.productSum, 12)}</dd>
            </div>
          </>
        )}
      </dl>
      {!negate && <p className="hint">{t('unit.readout.showNegHint')}</p>}
      <CopyAsCode op={axisAngleOperation(d, phi)} what="code.what.axisAngle" />
    </>
  );
}
