import { useId } from 'react';
import { radToDeg } from '../quaternion';
import { setSpeed, useStore } from '../state/store';
import { useT } from './useT';
import './SpeedControl.css';

/** Playback speed in degrees per second, 5–180. */
export function SpeedControl() {
  const t = useT();
  const id = useId();
  const speed = useStore((s) => s.speed);
  const degrees = Math.round(radToDeg(speed));
  return (
    <div className="speed-control">
      <label htmlFor={id}>{t('control.speed')}</label>
      <input
        id={id}
        type="range"
        min={5}
        max={180}
        step={5}
        value={degrees}
        aria-valuetext={`${degrees}°/s`}
        onChange={(e) => setSpeed((Number(e.currentTarget.value) * Math.PI) / 180)}
      />
      <span className="mono">{degrees}°/s</span>
    </div>
  );
}
