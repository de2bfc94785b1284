import type { ReactNode } from 'react';
import { PALETTE } from '../scene/palette';
import { useLiveState } from '../state/live';
import { type AngleId, setAngle, setPlaying, useStore } from '../state/store';
import { CompactSlider } from './CompactSlider';
import { angleDegrees, formatAngle } from './format';
import { useT } from './useT';
import './SheetBar.css';

const SPEC = {
  phi: { symbol: 'φ', label: 'control.phi', color: PALETTE.q },
  theta: { symbol: 'θ', label: 'control.theta', color: PALETTE.p },
} as const;

/** The chapter's main angle: its slider, and play/pause. */
export function MainAngleBar({ angle }: { readonly angle: AngleId }) {
  const t = useT();
  const spec = SPEC[angle];
  const value = useLiveState((s) => s[angle]);
  const playing = useStore((s) => s.playing[angle]);
  return (
    <>
      <CompactSlider
        label={t(spec.label)}
        symbol={spec.symbol}
        color={spec.color}
        degrees={angleDegrees(value, 0)}
        valueText={formatAngle(value)}
        onChange={(deg) => setAngle(angle, (deg * Math.PI) / 180)}
      />
      <button
        type="button"
        className="play-button"
        aria-pressed={playing}
        onClick={() => setPlaying(angle, !playing)}
      >
        <span aria-hidden="true">{playing ? '❚❚' : '▶'}</span>{' '}
        {t(playing ? 'control.pause' : 'control.play', { name: spec.symbol })}
      </button>
    </>
  );
}

interface SheetBarProps {
  /** Whether the sheet with every control is open. */
  readonly open: boolean;
  readonly onToggle: () => void;
  /** The element the toggle opens (the chapter's panel). */
  readonly controls: string;
  /** The chapter's main control, shown while the sheet is closed (none if it has none). */
  readonly children?: ReactNode;
}

/**
 * On a phone, the bar below the figure: the chapter's main control beside the picture, and the
 * toggle that opens the sheet with all of the chapter's controls, readouts and text. While the
 * sheet is open the bar is only its handle, so each control is on the page once.
 */
export function SheetBar({ open, onToggle, controls, children }: SheetBarProps) {
  const t = useT();
  return (
    <div className={open ? 'sheet-bar open' : 'sheet-bar'}>
      {!open && children}
      <button
        type="button"
        className="sheet-handle"
        aria-expanded={open}
        aria-controls={controls}
        aria-label={t(open ? 'app.hideControls' : 'app.showControls')}
        onClick={onToggle}
      >
        {open ? t('app.hideControls') : t('app.controls')}
        <span aria-hidden="true">{open ? ' ▾' : ' ▴'}</span>
      </button>
    </div>
  );
}
