import { useEffect, useState } from 'react';
import type { ChapterId } from '../state/chapters';
import type { Registry } from './buildRegistry';
import type { Chapter } from './manifest';

/**
 * The chapter to show for `id`: the loaded chapter, or, while it loads, the chapter shown before
 * (so the canvas and the panel never blank out), or null at the very start.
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
    registry.load(id).then(
      (chapter) => live && setState({ chapter, error: null }),
      (error: unknown) =>
        live &&
        setState((s) => ({
          ...s,
          error: error instanceof Error ? error : new Error(String(error)),
        })),
    );
    return () => {
      live = false;
    };
  }, [registry, id]);
  return state;
}
