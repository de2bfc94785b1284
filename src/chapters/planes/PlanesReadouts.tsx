import { formatAngle } from '../../components/format';
import { QuatReadout } from '../../components/QuatReadout';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { PLANE_IDS, planesView, turnedByPhi } from './model';
import { FRAME_NAMES } from './PlanesFigure';

const PLANE_NAMES = { wz: '(w, z)', xy: '(x, y)' } as const;

const degreesOrDash = (rad: number | null) => (rad === null ? '—' : formatAngle(rad));

/**
 * q, p and qp in the chosen frame, then for each plane the angles of p and qp and the turn
 * between them: φ in both planes in the q-frame (6.18). `data-value` keeps the exact radians.
 */
export function PlanesReadouts() {
  const t = useT();
  const s = useLiveState();
  const view = planesView(selectDerived(s), s);
  const frameName = t(FRAME_NAMES[s.frame]);
  const phi = formatAngle(s.phi);
  const both = PLANE_IDS.every((id) => turnedByPhi(view.turn[id], s.phi));
  const check = both
    ? t('planes.checkHolds', { phi })
    : s.frame === 'q'
      ? t('planes.checkQFrame', { phi })
      : t('planes.checkOther', {
          wz: degreesOrDash(view.turn.wz),
          xy: degreesOrDash(view.turn.xy),
          phi,
        });
  return (
    <>
      <p className="control-label">{t('planes.readoutHeading', { frame: frameName })}</p>
      <dl className="readouts">
        <QuatReadout id="q" name={t('object.q')} value={view.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('object.p')} value={view.p} color={PALETTE.p} />
        <QuatReadout id="qp" name={t('object.qp')} value={view.qp} color={PALETTE.product} />
      </dl>
      <table className="planes-turns">
        <thead>
          <tr>
            <th scope="col">{t('planes.plane')}</th>
            <th scope="col">{t('planes.argP')}</th>
            <th scope="col">{t('planes.argQp')}</th>
            <th scope="col">{t('planes.turned')}</th>
          </tr>
        </thead>
        <tbody>
          {PLANE_IDS.map((id) => (
            <tr key={id}>
              <th scope="row">{PLANE_NAMES[id]}</th>
              <td className="mono">{degreesOrDash(view.parts[id].p.angle)}</td>
              <td className="mono">{degreesOrDash(view.parts[id].qp.angle)}</td>
              <td className="mono" data-testid={`turn-${id}`} data-value={view.turn[id] ?? ''}>
                {degreesOrDash(view.turn[id])}
              </td>
            </tr>
          ))}
        </tbody>
      </table>
      <p className={both ? 'planes-check holds' : 'planes-check'} data-testid="turn-check">
        <span aria-hidden="true">{both ? '✓ ' : '○ '}</span>
        {check}
      </p>
      {PLANE_IDS.filter((id) => view.parts[id].p.angle === null).map((id) => (
        <p key={id} className="degenerate" role="note">
          {t('planes.zeroPart', { plane: PLANE_NAMES[id] })}
        </p>
      ))}
    </>
  );
}
