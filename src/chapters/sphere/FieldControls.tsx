import { useId } from 'react';
import { useT } from '../../components/useT';
import { MAX_FIELD } from './model';
import { setFieldCount, setRightFibres, useField } from './state';

/** How many fibres the field shows (0 hides it), and whether they are left or right fibres. */
export function FieldControls() {
  const t = useT();
  const id = useId();
  const { count, side } = useField();
  return (
    <fieldset className="sphere-field">
      <legend className="control-label">{t('sphere.field.legend')}</legend>
      <p className="control-label">
        <label htmlFor={id}>{t('sphere.field.count')}</label>
        <output htmlFor={id} className="sphere-field-count">
          {count}
        </output>
      </p>
      <input
        id={id}
        type="range"
        min={0}
        max={MAX_FIELD}
        step={1}
        value={count}
        aria-valuetext={String(count)}
        onChange={(e) => setFieldCount(Number(e.currentTarget.value))}
      />
      <p className="control-label">{t('sphere.field.side')}</p>
      <div className="button-row wrap">
        <button type="button" aria-pressed={side === 'left'} onClick={() => setRightFibres(false)}>
          {t('sphere.field.left')}
        </button>
        <button type="button" aria-pressed={side === 'right'} onClick={() => setRightFibres(true)}>
          {t('sphere.field.right')}
        </button>
      </div>
      <p className="hint">
        {t(side === 'left' ? 'sphere.field.hintLeft' : 'sphere.field.hintRight')}
      </p>
    </fieldset>
  );
}
