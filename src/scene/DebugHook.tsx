import { useThree } from '@react-three/fiber';
import { useLayoutEffect } from 'react';
import { setDebugProbe } from './debugHook';
import { debugProbe, setDebugRenderer } from './debugProbe';

/**
 * Hands the renderer, the scene and the camera to `window.__qgDebug` (./debugHook.ts, through ./debugProbe.ts). Rendered only in
 * builds made with VITE_QG_DEBUG=1, so a production build leaves it out.
 */
export function DebugHook() {
  const gl = useThree((s) => s.gl);
  const scene = useThree((s) => s.scene);
  const camera = useThree((s) => s.camera);
  // A layout effect: in place before the first frame (and so before data-ready) is drawn.
  useLayoutEffect(() => {
    setDebugRenderer({ gl, scene, camera });
    setDebugProbe(debugProbe);
    return () => {
      setDebugProbe(null);
      setDebugRenderer(null);
    };
  }, [gl, scene, camera]);
  return null;
}
