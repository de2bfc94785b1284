/** The page's read-only debug hook (src/scene/SceneCanvas.tsx), as the e2e tests see it. */
export interface DebugHook {
  memory(): { geometries: number; textures: number };
  render(): { frame: number; calls: number };
  nonFinite(): number;
  pixelRatio(): number;
  /** The shader programs compiled so far, as `type:cache key`. */
  programs(): string[];
}

declare global {
  interface Window {
    __qgDebug?: DebugHook;
    __qgContexts?: number;
  }
}
