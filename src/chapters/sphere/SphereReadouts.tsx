import { formatNumber } from '../../components/format';
import { Prose } from '../../components/Prose';
import { QuatReadout } from '../../components/QuatReadout';
import { useT } from '../../components/useT';
import type { Vec3 } from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { fieldLinking, fieldView, linkingText, sphereView } from './model';
import { fieldOf } from './state';

function plainVec(v: Vec3): string {
  return `(${formatNumber(v.x, 3)}, ${formatNumber(v.y, 3)}, ${formatNumber(v.z, 3)})`;
}

/** A point's projection, or "at infinity" for −1. */
function PointReadout({
  id,
  name,
  value,
  color,
}: {
  id: string;
  name: string;
  value: Vec3 | null;
  color: string;
}) {
  const t = useT();
  return (
    <div
      className="readout"
      data-testid={`readout-${id}`}
      data-vec={value ? `${value.x},${value.y},${value.z}` : 'infinity'}
    >
      <dt style={{ color }}>{name}</dt>
      <dd className="mono">{value ? plainVec(value) : t('sphere.readout.atInfinity')}</dd>
    </div>
  );
}

/**
 * q, p and qp with their projections; p's fibre as a circle (centre and radius) or a line; and
 * the linking number of two fibres of the field, computed by the Gauss integral.
 */
export function SphereReadouts() {
  const t = useT();
  const s = useLiveState();
  const d = selectDerived(s);
  const v = sphereView(d);
  const { count, side } = fieldOf(s);
  const field = fieldView(d, side, count);
  const linking = fieldLinking(d, field);
  const shape = v.orbit.shape;
  return (
    <>
      <dl className="readouts">
        <QuatReadout id="q" name={t('readout.q')} value={d.q} color={PALETTE.q} />
        <PointReadout id="sigmaQ" name={t('sphere.readout.sigmaQ')} value={v.q} color={PALETTE.q} />
        <QuatReadout id="p" name={t('readout.p')} value={d.p} color={PALETTE.p} />
        <PointReadout id="sigmaP" name={t('sphere.readout.sigmaP')} value={v.p} color={PALETTE.p} />
        <QuatReadout id="qp" name={t('object.qp')} value={d.qp} color={PALETTE.product} />
        <PointReadout
          id="sigmaQp"
          name={t('sphere.readout.sigmaQp')}
          value={v.qp}
          color={PALETTE.product}
        />
      </dl>
      <dl className="readouts">
        {shape.kind === 'circle' ? (
          <>
            <div className="readout" data-testid="readout-orbitCenter">
              <dt>{t('sphere.readout.orbitCenter')}</dt>
              <dd className="mono">{plainVec(shape.center)}</dd>
            </div>
            <div className="readout" data-testid="readout-orbitRadius" data-value={shape.radius}>
              <dt>{t('sphere.readout.orbitRadius')}</dt>
              <dd className="mono">{formatNumber(shape.radius, 4)}</dd>
            </div>
          </>
        ) : (
          <div className="readout" data-testid="readout-orbitLine">
            <dt>{t('sphere.readout.orbitLine')}</dt>
            <dd className="mono">{plainVec(shape.direction)}</dd>
          </div>
        )}
        <div
          className="readout"
          data-testid="readout-linking"
          data-value={linking === null ? '' : linking}
        >
          <dt>
            <Prose
              text={t(
                side === 'left' ? 'sphere.readout.linkingLeft' : 'sphere.readout.linkingRight',
              )}
            />
          </dt>
          <dd className="mono">
            {linking === null
              ? t(
                  field.fibres.length < 2
                    ? 'sphere.readout.linkingFew'
                    : 'sphere.readout.linkingLine',
                )
              : t('sphere.readout.linkingValue', {
                  rounded: linkingText(linking) ?? '',
                  value: formatNumber(linking, 3),
                })}
          </dd>
        </div>
      </dl>
    </>
  );
}
