import { formatDegrees, formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { QuatReadout } from '../../components/QuatReadout';
import { useT } from '../../components/useT';
import type { Vec3 } from '../../quaternion';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { COVER_COLORS } from './colors';
import { coverView } from './model';
import { coverState } from './state';

function plainVec(v: Vec3): string {
  return `(${formatNumber(v.x)}, ${formatNumber(v.y)}, ${formatNumber(v.z)})`;
}

/**
 * φ from 0 to 360° beside the rotation angle 2φ; q and −q; whether the die is back where it
 * started (R(q) = I) and whether q = −1; the largest difference between R(q) and R(−q); in the
 * ball and the belt, the belt's time t, the cross-section s and its point of the ball.
 */
export function CoverReadouts() {
  const t = useT();
  const d = useLiveState(selectDerived);
  const phi = useLiveState((s) => s.phi);
  const slice = coverState.useLive((s) => s);
  const v = coverView(d, phi, slice);
  const yesNo = (b: boolean) => t(b ? 'cover.readout.yes' : 'cover.readout.no');
  return (
    <>
      <dl className="readouts">
        <div className="readout" data-testid="readout-phiTurned" data-value={v.phiTurned}>
          <dt>{t('cover.readout.phi')}</dt>
          <dd className="mono">{formatDegrees(v.phiTurned)}</dd>
        </div>
        <div className="readout" data-testid="readout-rotationAngle" data-value={v.rotationAngle}>
          <dt>{t('cover.readout.angle')}</dt>
          <dd className="mono">{formatDegrees(v.rotationAngle)}</dd>
        </div>
        <QuatReadout id="q" name={t('readout.q')} value={v.q} color={COVER_COLORS.q} />
        <QuatReadout id="negQ" name="−q" value={v.negQ} color={COVER_COLORS.negQ} />
        <div
          className="readout"
          data-testid="readout-backToStart"
          data-value={v.identityDifference}
        >
          <dt>{t('cover.readout.back')}</dt>
          <dd>{yesNo(v.backToStart)}</dd>
        </div>
        <div className="readout" data-testid="readout-minusOne" data-value={v.qIsMinusOne ? 1 : 0}>
          <dt>{t('cover.readout.minusOne')}</dt>
          <dd>{yesNo(v.qIsMinusOne)}</dd>
        </div>
        <div
          className="readout"
          data-testid="readout-matrixDifference"
          data-value={v.matrixDifference}
        >
          <dt>{t('cover.readout.matrixDifference')}</dt>
          <dd className="mono">{formatNumber(v.matrixDifference, 12)}</dd>
        </div>
        {slice.view !== 'die' && (
          <>
            <div className="readout" data-testid="readout-t" data-value={v.t}>
              <dt>{t('cover.readout.t')}</dt>
              <dd className="mono">{formatDegrees(v.t)}</dd>
            </div>
            <QuatReadout
              id="object"
              name={t('cover.readout.object')}
              value={v.object}
              color={COVER_COLORS.q}
            />
          </>
        )}
        {slice.view === 'ball' && (
          <>
            <div className="readout" data-testid="readout-s" data-value={v.s}>
              <dt>{t('cover.readout.s')}</dt>
              <dd className="mono">{formatNumber(v.s, 2)}</dd>
            </div>
            <QuatReadout
              id="section"
              name={t('cover.readout.section')}
              value={v.section}
              color={COVER_COLORS.q}
            />
            <div className="readout" data-testid="readout-ballPoint">
              <dt>{t('cover.readout.ballPoint')}</dt>
              <dd className="mono">{plainVec(v.ballPoint)}</dd>
            </div>
          </>
        )}
      </dl>
      {v.qIsMinusOne && (
        <p className="degenerate" role="note">
          <Prose text={t('cover.degenerate.minusOne')} />
        </p>
      )}
      {slice.view === 'ball' && !v.loopCloses && (
        <p className="degenerate" role="note" data-testid="cover-loop-open">
          <Prose text={t('cover.degenerate.loopOpen')} />
        </p>
      )}
    </>
  );
}
