import { CopyAsCode } from '../../components/CopyAsCode';
import { formatAngle, formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { jplProduct, QuatReadout } from '../../components/QuatReadout';
import { rotationOperation } from '../../components/snippetOperations';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { useStore } from '../../state/store';
import { ROTATION_COLORS } from './colors';
import { leadProduct, leadRow, type RowId, rotationView, shownInStep, stepIn } from './model';
import { FACTORS, productName } from './names';
import { useConjStep } from './state';
import { TurnTable } from './TurnTable';

type ProductRow = Exclude<RowId, 'p'>;

/**
 * q, p and what the current step shows; φ beside 2φ; the scalar part kept; the measured turns;
 * and the degenerate cases said in words. Active, the result is q p q⁻¹; passive, q⁻¹ p q,
 * p's coordinates in the frame turned by q, with q p q⁻¹ only to compare.
 */
export function RotationReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const sense = useStore((s) => s.sense);
  const jpl = useStore((s) => s.product === 'jpl');
  const step = stepIn(useConjStep(), sense);
  const compare = useLiveState((s) => s.show.compare);
  const view = rotationView(d, phi);
  const shown = shownInStep(step);
  const lead = leadRow(sense);
  const what: { readonly [K in ProductRow]: string | undefined } = {
    pqInv: t('rotation.readout.pqInvWhat'),
    qpqInv: sense === 'passive' ? t('rotation.readout.activeWhat') : undefined,
    qInvP: t('rotation.readout.qInvPWhat'),
    qInvPq:
      sense === 'passive' ? t('rotation.readout.passiveWhat') : t('rotation.readout.qInvPqWhat'),
  };
  const rows: ProductRow[] = [];
  if (sense === 'passive') {
    rows.push('qInvPq');
    if (compare) rows.push('qpqInv');
  } else {
    if (shown.pqInv) rows.push('pqInv');
    if (shown.qpqInv) rows.push('qpqInv');
    if (compare) rows.push('qInvP', 'qInvPq');
  }
  const readout = (id: ProductRow) => {
    const tail = what[id] === undefined ? '' : ` (${what[id]})`;
    return (
      <QuatReadout
        key={id}
        id={id}
        name={`${FACTORS[id].join(' ')}${tail}`}
        jplName={`${jplProduct(...FACTORS[id])}${tail}`}
        value={d[id]}
        color={ROTATION_COLORS[id]}
      />
    );
  };
  const result = leadProduct(d, sense);
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('readout.q')} value={d.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('readout.p')} value={d.p} color={PALETTE.p} />
        {rows.map(readout)}
      </dl>
      <p className="hint" data-testid="rotation-angles">
        {t('readout.angles', { phi: formatAngle(phi), twoPhi: formatAngle(2 * phi) })}
      </p>
      <dl className="invariant" aria-describedby="rotation-kept-note">
        <div className="readout" data-testid="readout-p0" data-value={d.p.w}>
          <dt>{t('rotation.readout.p0')}</dt>
          <dd className="mono">{formatNumber(d.p.w)}</dd>
        </div>
        <div className="readout" data-testid="readout-r0" data-value={result.w}>
          <dt>{t('rotation.readout.r0', { product: productName(lead, jpl) })}</dt>
          <dd className="mono">{formatNumber(result.w)}</dd>
        </div>
      </dl>
      <p id="rotation-kept-note" className="hint">
        {t('rotation.readout.kept', { product: productName(lead, jpl) })}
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
      <CopyAsCode op={rotationOperation(d, sense)} what="code.what.rotate" />
    </>
  );
}
