import { useFrame } from '@react-three/fiber';
import { advancePlayhead } from '../state/playhead';

/**
 * Advances the playing angles by speed × the time since the last frame (playhead.ts), so
 * playback is frame-rate independent. The scene objects follow in the same frame: the
 * playhead tells them synchronously, before this frame is drawn.
 */
export function Player() {
  useFrame((_, delta) => advancePlayhead(delta));
  return null;
}
