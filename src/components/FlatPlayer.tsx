import { useEffect } from 'react';
import { advancePlayhead } from '../state/playhead';
import { useStore } from '../state/store';

/**
 * Advances the playing angles once per animation frame where no WebGL canvas does it (there
 * the canvas's render loop does, scene/Player.tsx). Without WebGL, Play still moves the angle,
 * the flat picture, the sliders and the numbers. It runs only while an angle plays.
 */
export function FlatPlayer() {
  const playing = useStore((s) => s.playing.phi || s.playing.theta);
  useEffect(() => {
    if (!playing) return;
    let last: number | null = null;
    let frame = requestAnimationFrame(function tick(now) {
      if (last !== null) advancePlayhead((now - last) / 1000);
      last = now;
      frame = requestAnimationFrame(tick);
    });
    return () => cancelAnimationFrame(frame);
  }, [playing]);
  return null;
}
