import { useT } from '../../components/useT';
import { offeredFrames } from '../../state/chapters';
import { useStore } from '../../state/store';
import { goToFrame } from './model';
import { useFrameStep } from './state';

const LABELS = { world: 'frame.world', q: 'frame.q', p: 'frame.p' } as const;

/**
 * The frame switch of this chapter. It looks and reads like the shared FrameSwitch, but a press
 * also sets the steps (world: none; a special frame: all three), and a button is pressed only
 * while what it names is shown, so it is not pressed half-way along the steps.
 */
export function FramesSwitch() {
  const t = useT();
  const frame = useStore((s) => s.frame);
  const step = useFrameStep();
  const shown = step === 0 ? 'world' : step === 3 ? frame : null;
  return (
    <fieldset className="frame-switch">
      <legend className="control-label">{t('control.frame')}</legend>
      <div className="button-row">
        {offeredFrames('frames').map((id) => (
          <button key={id} type="button" aria-pressed={id === shown} onClick={() => goToFrame(id)}>
            {t(LABELS[id])}
          </button>
        ))}
      </div>
      <p className="hint">{t('frames.switchNote')}</p>
    </fieldset>
  );
}
