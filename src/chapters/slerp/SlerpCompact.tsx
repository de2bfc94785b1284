import { useId } from 'react';
import { formatNumber } from '../../components/format';
import { useT } from '../../components/useT';
import { useLiveState } from '../../state/live';
import { setPhi, setPlaying, useStore } from '../../state/store';
import { SLERP_COLORS } from './colors';
import { phiOf, timeOf } from './model';

/** On a phone, beside the picture: the time t (0 to 1) and play, on one line. */
export function SlerpCompact() {
  const t = useT();
  const id = useId();
  const time = useLiveState((s) => timeOf(s.phi));
  const playing = useStore((s) => s.playing.phi);
  return (
    <>
      <div className="compact-slider">
        <label htmlFor={id} className="compact-symbol">
          <span className="swatch" style={{ background: SLERP_COLORS.short }} aria-hidden="true" />
          <span aria-hidden="true">t</span>
          <span className="visually-hidden">{t('slerp.t.label')}</span>
        </label>
        <input
          id={id}
          type="range"
          min={0}
          max={1}
          step={0.01}
          value={time}
          aria-valuetext={formatNumber(time, 2)}
          onChange={(e) => setPhi(phiOf(Number(e.currentTarget.value)))}
        />
        <output htmlFor={id} className="compact-value mono" aria-hidden="true">
          {formatNumber(time, 2)}
        </output>
      </div>
      <button
        type="button"
        className="play-button"
        aria-pressed={playing}
        onClick={() => setPlaying('phi', !playing)}
      >
        <span aria-hidden="true">{playing ? '❚❚' : '▶'}</span>{' '}
        {t(playing ? 'control.pause' : 'control.play', { name: 't' })}
      </button>
    </>
  );
}
