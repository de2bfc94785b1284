import { offeredFrames } from '../state/chapters';
import { type FrameId, setFrame, useStore } from '../state/store';
import { ChoiceButtons } from './ChoiceButtons';
import { useT } from './useT';

const LABELS = { world: 'frame.world', q: 'frame.q', p: 'frame.p' } as const;

/**
 * The frames the current chapter offers (its manifest's `frames`): the scene turns smoothly into
 * the chosen one, and the labelled axes are that frame's axes; the view is framed for it anew.
 */
export function FrameSwitch() {
  const t = useT();
  const current = useStore((s) => s.frame);
  const frames: readonly FrameId[] = offeredFrames(useStore((s) => s.chapter));
  return (
    <ChoiceButtons
      className="frame-switch"
      legend={t('control.frame')}
      choices={frames}
      chosen={current}
      onChoose={setFrame}
      label={(id) => t(LABELS[id])}
      wrap={false}
    />
  );
}
