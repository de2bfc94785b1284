import { CopyAsCode } from '../../components/CopyAsCode';
import { formatDegrees, formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { QuatReadout } from '../../components/QuatReadout';
import { useT } from '../../components/useT';
import { useLiveState } from '../../state/live';
import { SLERP_COLORS } from './colors';
import { slerpModel, slerpNow, slerpOperation, timeOf } from './model';
import { useSlerp } from './state';

/**
 * q₀, q₁, their dot product and whether the short way flips q₁; the angle Ω and the turns of
 * the two ways; at the current t, slerp both ways, nlerp and the Euler blend, and the Euler
 * angles of the ends.
 */
export function SlerpReadouts() {
  const t = useT();
  const slice = useSlerp((s) => s);
  const time = useLiveState((s) => timeOf(s.phi));
  const model = slerpModel(slice);
  const now = slerpNow(model, time);
  const { way } = model;
  const euler = (e: { x: number; y: number; z: number }) =>
    `(${formatDegrees(e.x)}, ${formatDegrees(e.y)}, ${formatDegrees(e.z)})`;
  return (
    <>
      <dl className="readouts">
        <div className="readout" data-testid="readout-t" data-value={time}>
          <dt>t</dt>
          <dd className="mono">{formatNumber(time, 2)}</dd>
        </div>
        <QuatReadout id="q0" name="q₀" value={way.q0} color={SLERP_COLORS.q0} />
        <QuatReadout id="q1" name="q₁" value={way.q1} color={SLERP_COLORS.q1} />
        <div className="readout" data-testid="readout-dot" data-value={way.dot}>
          <dt>q₀ · q₁</dt>
          <dd className="mono">{formatNumber(way.dot)}</dd>
        </div>
        <div className="readout" data-testid="readout-flipped" data-value={way.flipped ? 1 : 0}>
          <dt>{t('slerp.readout.flipped')}</dt>
          <dd>{t(way.flipped ? 'slerp.readout.yes' : 'slerp.readout.no')}</dd>
        </div>
        <div className="readout" data-testid="readout-shortTurn" data-value={way.shortTurn}>
          <dt>{t('slerp.readout.shortTurn')}</dt>
          <dd className="mono">{formatDegrees(way.shortTurn)}</dd>
        </div>
        <div className="readout" data-testid="readout-longTurn" data-value={way.longTurn}>
          <dt>{t('slerp.readout.longTurn')}</dt>
          <dd className="mono">{formatDegrees(way.longTurn)}</dd>
        </div>
        <QuatReadout
          id="short"
          name={t('slerp.readout.short')}
          value={now.at.short}
          color={SLERP_COLORS.short}
        />
        <QuatReadout
          id="long"
          name={t('slerp.readout.long')}
          value={now.at.long}
          color={SLERP_COLORS.long}
        />
        <QuatReadout
          id="nlerp"
          name={t('slerp.readout.nlerp')}
          value={now.at.nlerp}
          color={SLERP_COLORS.nlerp}
        />
        <QuatReadout
          id="euler"
          name={t('slerp.readout.euler')}
          value={now.at.euler}
          color={SLERP_COLORS.euler}
        />
        <div className="readout" data-testid="readout-euler0">
          <dt>{t('slerp.readout.euler0')}</dt>
          <dd className="mono">{euler(way.euler0)}</dd>
        </div>
        <div className="readout" data-testid="readout-euler1">
          <dt>{t('slerp.readout.euler1')}</dt>
          <dd className="mono">{euler(way.euler1)}</dd>
        </div>
      </dl>
      {way.kind === 'same' && (
        <p className="degenerate" role="note">
          <Prose text={t('slerp.degenerate.same')} />
        </p>
      )}
      {way.kind === 'opposite' && (
        <p className="degenerate" role="note">
          <Prose text={t('slerp.degenerate.opposite')} />
        </p>
      )}
      {model.nearLock && (
        <p className="degenerate" role="note" data-testid="slerp-lock">
          <Prose text={t('slerp.degenerate.lock')} />
        </p>
      )}
      <CopyAsCode op={slerpOperation(model, time)} what="code.what.slerp" />
    </>
  );
}
