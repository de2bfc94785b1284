import { ChoiceButtons } from '../../components/ChoiceButtons';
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
    <ChoiceButtons
      className="frame-switch"
      legend={t('control.frame')}
      choices={offeredFrames('frames')}
      chosen={shown}
      onChoose={goToFrame}
      label={(id) => t(LABELS[id])}
      wrap={false}
    >
      <p className="hint">{t('frames.switchNote')}</p>
    </ChoiceButtons>
  );
}
