import { formatAngle, formatDegrees, shownAngle } from '../../components/format';
import { Prose } from '../../components/Prose';
import { jplProduct, QuatReadout } from '../../components/QuatReadout';
import { formatSci } from '../../components/scientificNotation';
import { useT } from '../../components/useT';
import type { MessageKey } from '../../i18n';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { useStore } from '../../state/store';
import { matrixForms } from './model';

/**
 * q, p, qp, and the four checks in words: each is a rounding error, never more. Under JPL's
 * product qp is named p ⊗ q, and so are the products in the checks.
 */
export function MatricesReadouts() {
  const t = useT();
  const jpl = useStore((s) => s.product === 'jpl');
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const f = matrixForms(d, phi);
  const checks: readonly { id: string; label: MessageKey; value: number }[] = [
    { id: 'rotation', label: 'matrices.check.rotation', value: f.rotationDifference },
    {
      id: 'apply',
      label: jpl ? 'matrices.check.applyJpl' : 'matrices.check.apply',
      value: f.applyDifference,
    },
    {
      id: 'complex',
      label: jpl ? 'matrices.check.complexJpl' : 'matrices.check.complex',
      value: f.complexDifference,
    },
    {
      id: 'real',
      label: jpl ? 'matrices.check.realJpl' : 'matrices.check.real',
      value: f.realDifference,
    },
  ];
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('readout.q')} value={d.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('readout.p')} value={d.p} color={PALETTE.p} />
        <QuatReadout
          id="qp"
          name={t('readout.qp')}
          jplName={jplProduct('q', 'p')}
          value={d.qp}
          color={PALETTE.product}
        />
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
