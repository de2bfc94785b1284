import { resetView } from '../scene/view';
import { clearTraces, resetChoices } from '../state/store';
import { PresetPicker } from './PresetPicker';
import { SpeedControl } from './SpeedControl';
import { useT } from './useT';

/** Speed, presets, clearing traces, reset and reset view: the same in every 3D chapter. */
export function CommonControls({ traces = true }: { readonly traces?: boolean }) {
  const t = useT();
  return (
    <>
      <SpeedControl />
      <PresetPicker />
      <div className="button-row wrap">
        {traces && (
          <button type="button" onClick={clearTraces}>
            {t('control.clearTrace')}
          </button>
        )}
        <button type="button" onClick={resetView}>
          {t('control.resetView')}
        </button>
        <button type="button" onClick={resetChoices}>
          {t('control.reset')}
        </button>
      </div>
    </>
  );
}
