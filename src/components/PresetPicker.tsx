import { useId } from 'react';
import { PRESETS } from '../state/presets';
import { patchChoices } from '../state/store';
import { useT } from './useT';

/** Ready-made states of q and p, applied over the current choices. */
export function PresetPicker() {
  const t = useT();
  const id = useId();
  return (
    <div className="preset-picker">
      <label htmlFor={id}>{t('control.presets')}</label>
      <select
        id={id}
        value=""
        onChange={(e) => {
          const preset = PRESETS.find((p) => p.id === e.currentTarget.value);
          if (preset) patchChoices(preset.choices);
        }}
      >
        <option value="">{t('control.presetChoose')}</option>
        {PRESETS.map((p) => (
          <option key={p.id} value={p.id}>
            {t(p.label)}
          </option>
        ))}
      </select>
    </div>
  );
}
