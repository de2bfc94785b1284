import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { usePageStatus } from '../state/status';

/**
 * A lost WebGL context (a driver reset, too many contexts) is said in words, and when the browser
 * restores it, three rebuilds its GPU state and the scene is drawn again by itself.
 */
export function ContextLossWatch() {
  const gl = useThree((s) => s.gl);
  const invalidate = useThree((s) => s.invalidate);
  const get = useThree((s) => s.get);
  useEffect(() => {
    const canvas = gl.domElement;
    const lost = () => usePageStatus.setState({ contextLost: true });
    const restored = () => {
      usePageStatus.setState({ contextLost: false });
      // three rebuilds its GL state on restore (its own listener ran first) but not the
      // viewport, which falls back to the drawing buffer's size. setSize rounds a fractional
      // CSS size (704.6 px tall, say) where the buffer floors it, so the restored scene was drawn
      // one pixel lower than before: set the viewport as setSize set it.
      const { width, height } = get().size;
      gl.setViewport(0, 0, width, height);
      invalidate();
    };
    canvas.addEventListener('webglcontextlost', lost);
    canvas.addEventListener('webglcontextrestored', restored);
    return () => {
      canvas.removeEventListener('webglcontextlost', lost);
      canvas.removeEventListener('webglcontextrestored', restored);
    };
  }, [gl, invalidate, get]);
  return null;
}
