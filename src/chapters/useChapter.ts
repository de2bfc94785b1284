import { useEffect, useRef, useState } from 'react';
import type { ChapterId } from '../state/chapters';
import { loadRetrying } from '../state/retry';
import type { Registry } from './buildRegistry';
import type { Chapter, ChapterScene } from './manifest';

export interface ShownChapter {
  /**
   * The loaded chapter, or, while it loads, the chapter shown before (so the canvas and the
   * panel never blank out), or null at the very start.
   */
  readonly chapter: Chapter | null;
  /**
   * The 3D scene of `chapter`, once it has loaded; null for a chapter without one, without
   * WebGL, and, on the page's first chapter, while three.js is still on its way.
   */
  readonly scene: ChapterScene | null;
  /** Why the last try to load the chapter failed; it is tried again until it succeeds. */
  readonly error: Error | null;
}

/**
 * The chapter to show for `id`, and its scene where `withScene` (WebGL can start). The page's
 * first chapter shows its panel as soon as that has come, and its scene when three.js has: the
 * panel does not wait for most of the page's code. A later chapter is shown once both have
 * come, so that its panel never stands beside the scene of the chapter before.
 */
export function useChapter(registry: Registry, id: ChapterId, withScene: boolean): ShownChapter {
  const [state, setState] = useState<ShownChapter>(() => {
    const chapter = registry.loaded(id) ?? null;
    return {
      chapter,
      scene: chapter && withScene ? (registry.loadedScene(id) ?? null) : null,
      error: null,
    };
  });
  const shown = useRef(state.chapter);
  shown.current = state.chapter;
  useEffect(() => {
    let live = true;
    const wantsScene = withScene && registry.manifest(id).scene !== undefined;
    const sceneNow = () => (wantsScene ? (registry.loadedScene(id) ?? null) : null);
    const ready = registry.loaded(id);
    if (ready && (!wantsScene || sceneNow())) {
      setState({ chapter: ready, scene: sceneNow(), error: null });
      return;
    }
    // A failed load is said, and tried again until it comes or another chapter is chosen. The
    // scene's failure is the panel's to say only while the chapter shown before stays for it;
    // beside the chapter's own panel the page's status says it.
    const failed = (error: Error) => live && setState((s) => ({ ...s, error }));
    const switching = wantsScene && shown.current !== null;
    const panel = loadRetrying(() => registry.load(id), failed);
    const scene = wantsScene
      ? loadRetrying(
          () => registry.loadScene(id).then((s) => s ?? null),
          switching ? failed : undefined,
        )
      : null;
    if (scene && switching) {
      Promise.all([panel.loaded, scene.loaded]).then(
        ([chapter, loadedScene]) => live && setState({ chapter, scene: loadedScene, error: null }),
      );
    } else {
      panel.loaded.then((chapter) => live && setState({ chapter, scene: sceneNow(), error: null }));
      scene?.loaded.then(
        (loadedScene) =>
          live && setState((s) => (s.chapter?.id === id ? { ...s, scene: loadedScene } : s)),
      );
    }
    return () => {
      live = false;
      panel.stop();
      scene?.stop();
    };
  }, [registry, id, withScene]);
  return state;
}
