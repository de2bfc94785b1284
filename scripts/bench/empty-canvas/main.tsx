/**
 * The baseline of the fps bench: an R3F canvas with nothing in it, filling the window, drawing
 * every frame. What it costs is what react-three-fiber, three and software WebGL cost at all
 * (a clear and a composite of 1280×800 pixels), so the app's rate reads against it.
 * It exposes the same hooks as the app (data-ready, window.__qgDebug) so that the bench
 * measures both pages with the same code.
 */
import { Canvas, useFrame, useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { createRoot } from 'react-dom/client';

/** As the app's ReadyMarker: the debug hook, and data-ready once the first frame is drawn. */
function BenchHooks() {
  const gl = useThree((s) => s.gl);
  useEffect(() => {
    const hook = { memory: () => ({ ...gl.info.memory }), render: () => ({ ...gl.info.render }) };
    Object.defineProperty(window, '__qgDebug', { value: Object.freeze(hook), configurable: true });
  }, [gl]);
  useFrame(() => {
    if (document.documentElement.dataset.ready === 'true') return;
    requestAnimationFrame(() => {
      document.documentElement.dataset.ready = 'true';
    });
  });
  return null;
}

const container = document.getElementById('root');
if (!container) throw new Error('#root is missing');
createRoot(container).render(
  // The app's own settings: MSAA off, and it draws every frame while an angle plays.
  <Canvas frameloop="always" gl={{ antialias: false }}>
    <BenchHooks />
  </Canvas>,
);
