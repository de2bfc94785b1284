import { formatAngle, formatDegrees, formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { QuatReadout } from '../../components/QuatReadout';
import { useT } from '../../components/useT';
import type { MessageKey } from '../../i18n';
import { leftDegeneracy, rightDegeneracy } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { ARC_COLOR } from './colors';
import { triangleOf } from './model';
import { TriangleNotes } from './TriangleNotes';

const LEFT_NOTE = {
  pIsScalar: 'reciprocity.degenerateNScalar',
  pAlongN: 'reciprocity.degenerateNAlong',
} as const;
const RIGHT_NOTE = {
  qIsScalar: 'reciprocity.degenerateMScalar',
  qAlongM: 'reciprocity.degenerateMAlong',
} as const;

/** One labelled number, with its full precision in data-value for tests. */
function Value({ id, label, value }: { id: string; label: MessageKey; value: number }) {
  const t = useT();
  return (
    <div className="readout" data-testid={`readout-${id}`} data-value={value}>
      <dt>
        <Prose text={t(label)} />
      </dt>
      <dd className="mono">{formatNumber(value)}</dd>
    </div>
  );
}

/** q, p, qp; the product's distance to each axis beside that cylinder's radius; the triangle. */
export function ReciprocityReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const theta = useLiveState((s) => s.theta);
  const left = leftDegeneracy(d);
  const right = rightDegeneracy(d);
  const { sides } = triangleOf(d);
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('readout.q')} value={d.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('readout.p')} value={d.p} color={PALETTE.p} />
        <QuatReadout id="qp" name={t('readout.qp')} value={d.qp} color={PALETTE.product} />
      </dl>
      <p className="hint" data-testid="action-angles">
        {t('readout.turnLeft', { phi: formatAngle(phi) })}
        <br />
        {t('readout.turnRight', { theta: formatAngle(theta), minusTheta: formatAngle(-theta) })}
      </p>
      <dl className="invariant" aria-describedby="reciprocity-invariant-note">
        <Value id="radius-n" label="readout.radius" value={d.leftCylinder.radius} />
        <Value id="distance-n" label="readout.distance" value={d.qpDistanceToN} />
        <Value id="radius-m" label="right.radius" value={d.rightCylinder.radius} />
        <Value id="distance-m" label="right.distance" value={d.qpDistanceToM} />
      </dl>
      <p id="reciprocity-invariant-note" className="hint">
        {t('reciprocity.invariant')}
      </p>
      <p className="hint" data-testid="readout-sides">
        <span className="swatch" style={{ background: ARC_COLOR }} aria-hidden="true" />
        {t('reciprocity.sides')}:{' '}
        {sides
          .map(
            (s) =>
              `${t('reciprocity.side', { from: s.from, to: s.to })} ${
                s.angle === null ? t('reciprocity.sideMissing') : formatDegrees(s.angle)
              }`,
          )
          .join(', ')}
      </p>
      {left !== 'none' && (
        <p className="degenerate" role="note">
          <Prose text={t(LEFT_NOTE[left])} />
        </p>
      )}
      {right !== 'none' && (
        <p className="degenerate" role="note">
          <Prose text={t(RIGHT_NOTE[right])} />
        </p>
      )}
      <TriangleNotes d={d} />
    </>
  );
}
