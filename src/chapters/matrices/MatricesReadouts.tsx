import { formatAngle, formatDegrees, shownAngle } from '../../components/format';
import { Prose } from '../../components/Prose';
import { QuatReadout } from '../../components/QuatReadout';
import { formatSci } from '../../components/scientificNotation';
import { useT } from '../../components/useT';
import type { MessageKey } from '../../i18n';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { matrixForms } from './model';

/** q, p, qp, and the four checks in words: each is a rounding error, never more. */
export function MatricesReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const f = matrixForms(d, phi);
  const checks: readonly { id: string; label: MessageKey; value: number }[] = [
    { id: 'rotation', label: 'matrices.check.rotation', value: f.rotationDifference },
    { id: 'apply', label: 'matrices.check.apply', value: f.applyDifference },
    { id: 'complex', label: 'matrices.check.complex', value: f.complexDifference },
    { id: 'real', label: 'matrices.check.real', value: f.realDifference },
  ];
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('readout.q')} value={d.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('readout.p')} value={d.p} color={PALETTE.p} />
        <QuatReadout id="qp" name={t('readout.qp')} value={d.qp} color={PALETTE.product} />
      </dl>
      <p className="hint">
        {t('readout.angles', { phi: formatAngle(phi), twoPhi: formatDegrees(2 * shownAngle(phi)) })}
      </p>
      <dl className="matrices-checks">
        {checks.map((c) => (
          <div
            key={c.id}
            className="readout"
            data-testid={`matrices-check-${c.id}`}
            data-value={c.value}
          >
            <dt>
              <Prose text={t(c.label)} />
            </dt>
            <dd className="mono">{formatSci(c.value)}</dd>
          </div>
        ))}
      </dl>
      <p className="hint">{t('matrices.checksNote')}</p>
    </>
  );
}
