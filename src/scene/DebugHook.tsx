import { useThree } from '@react-three/fiber';
import { useLayoutEffect } from 'react';

/**
 * `window.__qgDebug`, a read-only window into the renderer for the e2e tests and the bench
 * (e2e/debug-hook.ts describes it). Rendered only in builds made with VITE_QG_DEBUG=1, so a
 * production build leaves it out.
 */
export function DebugHook() {
  const gl = useThree((s) => s.gl);
  const scene = useThree((s) => s.scene);
  // A layout effect: in place before the first frame (and so before data-ready) is drawn.
  useLayoutEffect(() => {
    const hook = {
      memory: () => ({ ...gl.info.memory }),
      render: () => ({ ...gl.info.render }),
      /** The shader programs compiled so far, as `material type:cache key`. */
      programs: () => (gl.info.programs ?? []).map((p) => `${p.name}:${p.cacheKey}`),
      /** The canvas's pixel ratio now (it drops while an angle plays on a slow machine). */
      pixelRatio: () => gl.getPixelRatio(),
      /** How many numbers in the scene's vertex buffers and transforms are not finite. */
      nonFinite: () => {
        let count = 0;
        const scan = (values: ArrayLike<number>) => {
          for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i] ?? 0)) count++;
        };
        scene.traverse((object) => {
          scan(object.matrixWorld.elements);
          const geometry = (object as { geometry?: { attributes?: Record<string, unknown> } })
            .geometry;
          for (const attribute of Object.values(geometry?.attributes ?? {})) {
            const a = attribute as {
              array?: ArrayLike<number>;
              data?: { array: ArrayLike<number> };
            };
            scan(a.data?.array ?? a.array ?? []);
          }
        });
        return count;
      },
    };
    Object.defineProperty(window, '__qgDebug', { value: Object.freeze(hook), configurable: true });
  }, [gl, scene]);
  return null;
}
