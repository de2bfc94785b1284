import { PresetPicker } from '../../components/PresetPicker';
import { QuatControls } from '../../components/QuatControls';
import { SpeedControl } from '../../components/SpeedControl';
import { useT } from '../../components/useT';
import { resetChoices } from '../../state/store';

/** q and p (angles with play, and axes), speed, presets and reset: there is no 3D view here. */
export function MatricesControls() {
  const t = useT();
  return (
    <>
      <QuatControls which="q" rotationNote />
      <QuatControls which="p" />
      <SpeedControl />
      <PresetPicker />
      <div className="button-row">
        <button type="button" onClick={resetChoices}>
          {t('control.reset')}
        </button>
      </div>
    </>
  );
}
