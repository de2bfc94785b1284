import { useId } from 'react';
import { radToDeg } from '../quaternion';
import { MAX_SPEED, MIN_SPEED } from '../state/defaults';
import { setSpeed, useStore } from '../state/store';
import { useT } from './useT';
import './SpeedControl.css';

/** The slider's range in degrees per second: the link's (speed=), so every speed has a place. */
const MIN_DEGREES = Math.round(radToDeg(MIN_SPEED));
const MAX_DEGREES = Math.round(radToDeg(MAX_SPEED));

/** Playback speed in degrees per second, 1–360 in steps of 1, as the link allows. */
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
        min={MIN_DEGREES}
        max={MAX_DEGREES}
        step={1}
        value={degrees}
        aria-valuetext={`${degrees}°/s`}
        onChange={(e) => setSpeed((Number(e.currentTarget.value) * Math.PI) / 180)}
      />
      <span className="mono">{degrees}°/s</span>
    </div>
  );
}
