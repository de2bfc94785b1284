import { useId } from 'react';
import { formatNumber, formatTuple } from '../../components/format';
import { QuatReadout } from '../../components/QuatReadout';
import { useT } from '../../components/useT';
import {
  type ComponentOrder,
  type Components,
  EULER_ORDERS,
  type RotationInput,
} from '../../quaternion';
import { PALETTE } from '../../scene/palette';
import { useStore } from '../../state/store';
import { useConvertModel } from './model';
import { readingOrder, useConvert } from './state';

const numbers = (values: readonly number[], digits = 4) => formatTuple(values, digits);

/** What the text was read as, in words. */
function readAs(t: ReturnType<typeof useT>, input: RotationInput, order: ComponentOrder): string {
  switch (input.kind) {
    case 'quaternion': {
      const basis = input.basis;
      if (basis.code === 'library') return t(`convert.readAs.library.${basis.library}`);
      if (basis.code === 'ambiguous')
        return t('convert.readAs.quaternion.ambiguous', { order: t(`conv.order.short.${order}`) });
      return t(`convert.readAs.quaternion.${basis.code}`);
    }
    case 'axisAngle':
    case 'rotationVector':
    case 'matrix':
      return t(`convert.readAs.${input.kind}`);
    case 'euler':
      return t('convert.readAs.euler', {
        order: input.euler.order,
        frame: t(`convert.frame.${input.euler.frame}`),
      });
  }
}

/**
 * The pasted text as it was read, and the same rotation in every form: the quaternion in both
 * orders and with both signs, axis and angle, the matrix, and the Euler angles in all 12 orders,
 * intrinsic and extrinsic, with gimbal lock flagged.
 */
export function ConvertReadouts() {
  const t = useT();
  const id = useId();
  const model = useConvertModel();
  const jpl = useStore((s) => s.product === 'jpl');
  const readerOrder = useStore((s) => s.order);
  const chosenOrder = useConvert((s) => s.order);
  const passive = useStore((s) => s.sense === 'passive');
  if (!model) return null;
  const meaning = jpl && passive ? 'both' : jpl ? 'jpl' : passive ? 'passive' : null;
  const { input, forms } = model;
  const order = (c: Components, names: string) => `${names} = ${numbers(c)}`;
  return (
    <>
      <p className="convert-read-as" data-testid="convert-read-as">
        {readAs(t, input, readingOrder(chosenOrder, readerOrder))}
      </p>
      {input.kind === 'quaternion' && Math.abs(input.norm - 1) > 1e-9 && (
        <p className="hint" data-testid="convert-norm">
          {t('convert.normalised', { norm: formatNumber(input.norm, 6) })}
        </p>
      )}
      {meaning && (
        <p className="degenerate" role="note" data-testid="convert-meaning">
          {t(`convert.meaning.${meaning}`)}
        </p>
      )}
      <dl className="readouts">
        {model.inverted && (
          <QuatReadout
            id="read"
            name={t('convert.form.read')}
            value={model.read}
            color={PALETTE.p}
          />
        )}
        <QuatReadout
          id="rotation"
          name={model.inverted ? t('convert.form.hamilton') : 'q'}
          value={forms.quaternion}
          color={PALETTE.q}
        />
        <div className="readout" data-testid="readout-wxyz">
          <dt>{t(model.inverted ? 'convert.form.wxyzInverse' : 'convert.form.wxyz')}</dt>
          <dd className="mono">{order(forms.components.wxyz, '(w, x, y, z)')}</dd>
        </div>
        <div className="readout" data-testid="readout-xyzw">
          <dt>{t(model.inverted ? 'convert.form.xyzwInverse' : 'convert.form.xyzw')}</dt>
          <dd className="mono">{order(forms.components.xyzw, '(x, y, z, w)')}</dd>
        </div>
        <div className="readout" data-testid="readout-negated">
          <dt>{t(model.inverted ? 'convert.form.negatedInverse' : 'convert.form.negated')}</dt>
          <dd className="mono">
            {order(forms.components.negatedWxyz, '(w, x, y, z)')}
            <br />
            {order(forms.components.negatedXyzw, '(x, y, z, w)')}
          </dd>
        </div>
        <div className="readout" data-testid="readout-axisAngle">
          <dt>{t('convert.form.axisAngle')}</dt>
          <dd className="mono">
            {t('convert.form.axisAngleValue', {
              axis: numbers([
                forms.axisAngle.axis.x,
                forms.axisAngle.axis.y,
                forms.axisAngle.axis.z,
              ]),
              angle: formatNumber(forms.axisAngle.degrees, 3),
            })}
          </dd>
        </div>
        <div className="readout" data-testid="readout-matrix">
          <dt>{t('convert.form.matrix')}</dt>
          <dd className="mono">
            {forms.matrix.map((row, i) => (
              // biome-ignore lint/suspicious/noArrayIndexKey: the matrix's three rows
              <span key={i} className="convert-row">
                {numbers(row)}
              </span>
            ))}
          </dd>
        </div>
      </dl>
      <h3 className="convert-euler-title" id={`${id}-euler`}>
        {t('convert.euler.caption')}
      </h3>
      {/* A narrow panel scrolls the table in its own box, which the keyboard can reach. */}
      <section
        className="convert-euler-scroll"
        aria-labelledby={`${id}-euler`}
        // biome-ignore lint/a11y/noNoninteractiveTabindex: a scrolling region must take focus
        tabIndex={0}
      >
        <table
          className="convert-euler"
          data-testid="convert-euler"
          aria-labelledby={`${id}-euler`}
        >
          <thead>
            <tr>
              <th scope="col">{t('convert.euler.order')}</th>
              <th scope="col">{t('convert.euler.axes')}</th>
              <th scope="col">{t('convert.euler.angles')}</th>
            </tr>
          </thead>
          {/* One group of two rows an order: about the moving axes, then the fixed ones. */}
          {EULER_ORDERS.map((order) => (
            <tbody key={order}>
              {(['intrinsic', 'extrinsic'] as const).map((frame, row) => {
                const e = forms.euler.find((r) => r.order === order && r.frame === frame);
                if (!e) return null;
                return (
                  <tr key={frame} data-testid={`euler-${order}-${frame}`}>
                    {row === 0 && (
                      <th scope="rowgroup" rowSpan={2}>
                        {order}
                      </th>
                    )}
                    <td>{t(`convert.frame.${frame}`)}</td>
                    <td className="mono" data-lock={e.lockedAngle !== null || undefined}>
                      {e.degrees.map((d) => `${formatNumber(d, 1)}°`).join(', ')}
                      {e.lockedAngle !== null && (
                        <span className="convert-lock">{t('convert.euler.lock')}</span>
                      )}
                    </td>
                  </tr>
                );
              })}
            </tbody>
          ))}
        </table>
      </section>
    </>
  );
}
