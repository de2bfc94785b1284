import { CopyAsCode } from '../../components/CopyAsCode';
import { formatAngle, formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { QuatReadout } from '../../components/QuatReadout';
import { rotationOperation } from '../../components/snippetOperations';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { ROTATION_COLORS } from './colors';
import { asConjStep, type RowId, rotationView, shownInStep } from './model';
import { useConjStep } from './state';
import { TurnTable } from './TurnTable';

/**
 * q, p and what the current step shows; φ beside 2φ; the scalar part kept; the measured turns;
 * and the degenerate cases said in words.
 */
export function RotationReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const step = asConjStep(useConjStep());
  const compare = useLiveState((s) => s.show.compare);
  const view = rotationView(d, phi);
  const shown = shownInStep(step);
  const rows: Exclude<RowId, 'p'>[] = [];
  if (shown.pqInv) rows.push('pqInv');
  if (shown.qpqInv) rows.push('qpqInv');
  if (compare) rows.push('qInvP', 'qInvPq');
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('readout.q')} value={d.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('readout.p')} value={d.p} color={PALETTE.p} />
        {shown.pqInv && (
          <QuatReadout
            id="pqInv"
            name={t('rotation.readout.pqInv')}
            value={d.pqInv}
            color={ROTATION_COLORS.pqInv}
          />
        )}
        {shown.qpqInv && (
          <QuatReadout
            id="qpqInv"
            name={t('rotation.readout.qpqInv')}
            value={d.qpqInv}
            color={ROTATION_COLORS.qpqInv}
          />
        )}
        {compare && (
          <>
            <QuatReadout
              id="qInvP"
              name={t('rotation.readout.qInvP')}
              value={d.qInvP}
              color={ROTATION_COLORS.qInvP}
            />
            <QuatReadout
              id="qInvPq"
              name={t('rotation.readout.qInvPq')}
              value={d.qInvPq}
              color={ROTATION_COLORS.qInvPq}
            />
          </>
        )}
      </dl>
      <p className="hint" data-testid="rotation-angles">
        {t('readout.angles', { phi: formatAngle(phi), twoPhi: formatAngle(2 * phi) })}
      </p>
      <dl className="invariant" aria-describedby="rotation-kept-note">
        <div className="readout" data-testid="readout-p0" data-value={d.p.w}>
          <dt>{t('rotation.readout.p0')}</dt>
          <dd className="mono">{formatNumber(d.p.w)}</dd>
        </div>
        <div className="readout" data-testid="readout-r0" data-value={d.qpqInv.w}>
          <dt>{t('rotation.readout.r0')}</dt>
          <dd className="mono">{formatNumber(d.qpqInv.w)}</dd>
        </div>
      </dl>
      <p id="rotation-kept-note" className="hint">
        {t('rotation.readout.kept')}
      </p>
      <TurnTable view={view} rows={rows} />
      <p className="hint">{t('rotation.table.note')}</p>
      {view.onAxis && (
        <p className="degenerate" role="note">
          <Prose text={t('rotation.degenerate.onAxis')} />
        </p>
      )}
      {view.pScalar && (
        <p className="degenerate" role="note">
          <Prose text={t('rotation.degenerate.pScalar')} />
        </p>
      )}
      {view.qScalar && (
        <p className="degenerate" role="note">
          <Prose text={t('rotation.degenerate.qScalar')} />
        </p>
      )}
      <CopyAsCode op={rotationOperation(d)} what="code.what.rotate" />
    </>
  );
}
