import { useId } from 'react';
import { CommonControls } from '../../components/CommonControls';
import { NumberSlider } from '../../components/NumberSlider';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';
import { useT } from '../../components/useT';
import { type AlgebraView, INVERSE_SCALE, setAlgebra, useAlgebra } from './state';

const VIEWS: readonly { id: AlgebraView; label: 'algebra.view.product' | 'algebra.view.basis' }[] =
  [
    { id: 'product', label: 'algebra.view.product' },
    { id: 'basis', label: 'algebra.view.basis' },
  ];

/** The 3D picture to show and its inputs; u = q and v = p come from the shared controls. */
export function AlgebraControls() {
  const t = useT();
  const name = useId();
  const view = useAlgebra((s) => s.view);
  const turn = useAlgebra((s) => s.turn);
  const scale = useAlgebra((s) => s.scale);
  return (
    <>
      <fieldset>
        <legend className="control-label">{t('algebra.view.legend')}</legend>
        {VIEWS.map((v) => (
          <label key={v.id} className="toggle">
            <input
              type="radio"
              name={name}
              value={v.id}
              checked={view === v.id}
              onChange={() => setAlgebra({ view: v.id })}
            />
            {t(v.label)}
          </label>
        ))}
      </fieldset>
      {view === 'product' ? (
        <>
          <p className="hint">{t('algebra.uvNote')}</p>
          <QuatControls which="q" />
          <QuatControls which="p" />
        </>
      ) : (
        <NumberSlider
          label={t('algebra.turn')}
          inputLabel={t('algebra.turnInput')}
          value={turn * 100}
          min={0}
          max={100}
          step={1}
          digits={0}
          unit="%"
          onChange={(percent) => setAlgebra({ turn: percent / 100 })}
        />
      )}
      <NumberSlider
        label={t('algebra.scale')}
        inputLabel={t('algebra.scaleInput')}
        value={scale}
        min={INVERSE_SCALE.min}
        max={INVERSE_SCALE.max}
        step={INVERSE_SCALE.step}
        digits={2}
        onChange={(s) => setAlgebra({ scale: s })}
      />
      <CommonControls traces={false} />
      <ToggleList
        items={[
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
        ]}
      />
    </>
  );
}
