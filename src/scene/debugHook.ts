/**
 * `window.__qgDebug`, a read-only window into the renderer for the e2e tests and the bench
 * (e2e/debug-hook.ts describes it). It exists only in builds made with VITE_QG_DEBUG=1: main.tsx
 * installs it at start, so it is there on every page, and the canvas hands it its renderer when
 * it mounts (DebugHook.tsx). Before that (a 2D chapter, whose hidden canvas draws nothing) it
 * reports what is true of a page without a scene: nothing allocated, nothing drawn.
 */
import type { Object3D, WebGLRenderer } from 'three';

let current: { readonly gl: WebGLRenderer; readonly scene: Object3D } | null = null;

/** Called by the canvas: the renderer and the scene the hook reports on (null when it unmounts). */
export function setDebugRenderer(renderer: typeof current): void {
  current = renderer;
}

/** How many numbers in the scene's vertex buffers and transforms are not finite. */
function nonFinite(scene: Object3D): number {
  let count = 0;
  const scan = (values: ArrayLike<number>) => {
    for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i] ?? 0)) count++;
  };
  scene.traverse((object) => {
    scan(object.matrixWorld.elements);
    const geometry = (object as { geometry?: { attributes?: Record<string, unknown> } }).geometry;
    for (const attribute of Object.values(geometry?.attributes ?? {})) {
      const a = attribute as { array?: ArrayLike<number>; data?: { array: ArrayLike<number> } };
      scan(a.data?.array ?? a.array ?? []);
    }
  });
  return count;
}

/** Defines `window.__qgDebug` (once). */
export function installDebugHook(): void {
  const hook = {
    memory: () => (current ? { ...current.gl.info.memory } : { geometries: 0, textures: 0 }),
    render: () => (current ? { ...current.gl.info.render } : { frame: 0, calls: 0 }),
    /** The shader programs compiled so far, as `material type:cache key`. */
    programs: () => (current?.gl.info.programs ?? []).map((p) => `${p.name}:${p.cacheKey}`),
    /** The canvas's pixel ratio now (it drops while an angle plays on a slow machine). */
    pixelRatio: () => current?.gl.getPixelRatio() ?? window.devicePixelRatio,
    nonFinite: () => (current ? nonFinite(current.scene) : 0),
  };
  Object.defineProperty(window, '__qgDebug', { value: Object.freeze(hook), configurable: true });
}
