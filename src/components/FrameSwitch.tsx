import { offeredFrames } from '../state/chapters';
import { type FrameId, setFrame, useStore } from '../state/store';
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
    <fieldset className="frame-switch">
      <legend className="control-label">{t('control.frame')}</legend>
      <div className="button-row">
        {frames.map((id) => (
          <button key={id} type="button" aria-pressed={id === current} onClick={() => setFrame(id)}>
            {t(LABELS[id])}
          </button>
        ))}
      </div>
    </fieldset>
  );
}
