import { useEffect, useState } from 'react';
import type { ChapterId } from '../state/chapters';
import { loadRetrying } from '../state/retry';
import type { Registry } from './buildRegistry';
import type { Chapter } from './manifest';

/**
 * The chapter to show for `id`: the loaded chapter, or, while it loads, the chapter shown before
 * (so the canvas and the panel never blank out), or null at the very start. A load that fails
 * gives `error`, and is tried again until it succeeds.
 */
export function useChapter(
  registry: Registry,
  id: ChapterId,
): { chapter: Chapter | null; error: Error | null } {
  const [state, setState] = useState<{ chapter: Chapter | null; error: Error | null }>(() => ({
    chapter: registry.loaded(id) ?? null,
    error: null,
  }));
  useEffect(() => {
    let live = true;
    const ready = registry.loaded(id);
    if (ready) {
      setState({ chapter: ready, error: null });
      return;
    }
    // A failed load is said, and tried again until it comes or another chapter is chosen.
    const loading = loadRetrying(
      () => registry.load(id),
      (error) => live && setState((s) => ({ ...s, error })),
    );
    loading.loaded.then((chapter) => live && setState({ chapter, error: null }));
    return () => {
      live = false;
      loading.stop();
    };
  }, [registry, id]);
  return state;
}
