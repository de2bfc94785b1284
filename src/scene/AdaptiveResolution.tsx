import { useFrame, useThree } from '@react-three/fiber';
import { useEffect, useRef } from 'react';
import { ResolutionGovernor } from './resolutionGovernor';

/**
 * What the last playback learned: the scale that held the budget, and whether a step above it
 * failed. The next playback starts from there rather than learning the machine again.
 */
const learned = { scale: 1, capped: false };

/**
 * Dynamic resolution while an angle plays (see resolutionGovernor.ts). At rest the frame is
 * drawn at full resolution again, so a paused figure, a screenshot and a PNG export are always
 * sharp. Labels are DOM text and keep their sharpness throughout.
 */
export function AdaptiveResolution({ playing }: { readonly playing: boolean }) {
  const setDpr = useThree((s) => s.setDpr);
  const initial = useThree((s) => s.viewport.initialDpr);
  const governor = useRef<ResolutionGovernor | null>(null);
  useEffect(() => {
    governor.current = playing ? new ResolutionGovernor(learned.scale, learned.capped) : null;
    setDpr(initial * (playing ? learned.scale : 1));
  }, [playing, initial, setDpr]);
  useFrame(() => {
    const g = governor.current;
    if (!g) return;
    const scale = g.frame(performance.now());
    if (scale === null) return;
    learned.scale = scale;
    learned.capped = g.isCapped;
    setDpr(initial * scale);
  });
  return null;
}
