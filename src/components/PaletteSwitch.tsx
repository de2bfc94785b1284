import { PALETTES } from '../scene/palette';
import { setPalette, useStore } from '../state/store';
import { useT } from './useT';
import './PaletteSwitch.css';

/** The three main colours of the colour-blind-safe palette, as the button's picture. */
const PREVIEW = [PALETTES.cb.q, PALETTES.cb.p, PALETTES.cb.product];

/**
 * Switches to the colour-blind-safe palette and back (the link's `palette=cb`). Its picture
 * shows the colours it gives; its name and its tooltip say what it does.
 */
export function PaletteSwitch() {
  const t = useT();
  const palette = useStore((s) => s.palette);
  const safe = palette === 'cb';
  return (
    <button
      type="button"
      className="palette-switch"
      aria-pressed={safe}
      title={t('palette.hint')}
      onClick={() => setPalette(safe ? 'default' : 'cb')}
    >
      <span className="palette-dots" aria-hidden="true">
        {PREVIEW.map((colour) => (
          <span key={colour} style={{ background: colour }} />
        ))}
      </span>
      <span className="visually-hidden">{t('palette.switch')}</span>
    </button>
  );
}
