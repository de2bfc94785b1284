import { FRAME_IDS, type FrameId, setFrame, useStore } from '../state/store';
import { useT } from './useT';

const LABELS = { world: 'frame.world', q: 'frame.q', p: 'frame.p' } as const;

/** World, q-frame or p-frame: the whole scene turns smoothly, and the view is framed for it anew. */
export function FrameSwitch({ frames = FRAME_IDS }: { readonly frames?: readonly FrameId[] }) {
  const t = useT();
  const current = useStore((s) => s.frame);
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
