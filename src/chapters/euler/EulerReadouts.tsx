import { formatAngle } from '../../components/format';
import { QuatReadout } from '../../components/QuatReadout';
import { useT } from '../../components/useT';
import type { EulerReading } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { ANGLE_SYMBOLS } from './colors';
import { eulerModel } from './model';
import { eulerState } from './state';

/** Three angles as the table shows them, or the reading's with its lock flagged. */
const triple = (angles: readonly number[]) => angles.map((a) => formatAngle(a, 1)).join(', ');

/** What the reading back says at the lock: which angle was set to 0, and what the other carries. */
export function branchNote(t: ReturnType<typeof useT>, reading: EulerReading): string | null {
  const locked = reading.lockedCombination;
  if (reading.lockedAngle === null || !locked) return null;
  const zeroed = reading.lockedAngle;
  const carrier = zeroed === 2 ? 0 : 2;
  return t('euler.lock.branch', {
    combination: `${ANGLE_SYMBOLS[0]} ${locked.sign === 1 ? '+' : '−'} ${ANGLE_SYMBOLS[2]}`,
    value: formatAngle(locked.value, 1),
    zeroed: ANGLE_SYMBOLS[zeroed],
    carrier: ANGLE_SYMBOLS[carrier],
  });
}

/**
 * The orientation as a quaternion (w first), the angles read back from it in this order with
 * the branch stated at the lock, the lock's note, the same orientation in the main orders, and
 * the note that the quaternion has no such singular point.
 */
export function EulerReadouts() {
  const t = useT();
  const model = eulerState.useLive((s) => eulerModel(s));
  const { reading } = model;
  const branch = branchNote(t, reading);
  const frameName = (f: 'intrinsic' | 'extrinsic') =>
    t(f === 'intrinsic' ? 'euler.frame.intrinsicShort' : 'euler.frame.extrinsicShort');
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="rotation" name="q" value={model.rotation} color={PALETTE.trace} />
        <div className="readout" data-testid="euler-readback">
          <dt>{t('euler.readback', { order: model.order, frame: frameName(model.frame) })}</dt>
          <dd className="mono">
            {`${ANGLE_SYMBOLS.join(', ')} = ${triple(reading.angles)}`}
            {branch && (
              <>
                <br />
                {branch}
              </>
            )}
          </dd>
        </div>
      </dl>
      {model.locked ? (
        <p className="euler-lock" role="status" data-testid="euler-lock">
          <strong>{t('euler.lock.title')}</strong> {t('euler.lock.note')}
        </p>
      ) : model.near ? (
        <p className="hint" data-testid="euler-near">
          {t('euler.near', { distance: formatAngle(model.distanceToLock, 1) })}
        </p>
      ) : null}
      <table className="euler-others" data-testid="euler-others">
        <caption>{t('euler.others.caption')}</caption>
        <thead>
          <tr>
            <th scope="col">{t('euler.others.order')}</th>
            <th scope="col">{frameName('intrinsic')}</th>
            <th scope="col">{frameName('extrinsic')}</th>
          </tr>
        </thead>
        <tbody>
          {model.others
            .filter((o) => o.frame === 'intrinsic')
            .map((o) => {
              const extrinsic = model.others.find(
                (e) => e.order === o.order && e.frame === 'extrinsic',
              );
              const cell = (r: EulerReading | undefined) =>
                r && (
                  <td className="mono" data-lock={r.lockedAngle !== null || undefined}>
                    {triple(r.angles)}
                    {r.lockedAngle !== null && ' *'}
                  </td>
                );
              return (
                <tr key={o.order} aria-current={o.order === model.order || undefined}>
                  <th scope="row">{o.order}</th>
                  {cell(o.reading)}
                  {cell(extrinsic?.reading)}
                </tr>
              );
            })}
        </tbody>
      </table>
      {model.others.some((o) => o.reading.lockedAngle !== null) && (
        <p className="hint">{t('euler.others.lock')}</p>
      )}
      <p className="hint" data-testid="euler-slerp">
        {t('euler.slerp.note')}
      </p>
    </>
  );
}
