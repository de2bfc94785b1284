import { useFrame, useThree } from '@react-three/fiber';

/** Marks <html data-ready="true"> once the first frame has been drawn, for tests and embeds. */
export function ReadyMarker() {
  const gl = useThree((s) => s.gl);
  const invalidate = useThree((s) => s.invalidate);
  useFrame(() => {
    if (document.documentElement.dataset.ready === 'true') return;
    // Drawn but hidden (a chapter still loading its panel) is not ready yet: look again on the
    // next frame, which on-demand rendering would not otherwise draw.
    if (gl.domElement.checkVisibility?.() === false) {
      requestAnimationFrame(() => invalidate());
      return;
    }
    requestAnimationFrame(() => {
      document.documentElement.dataset.ready = 'true';
    });
  });
  return null;
}
