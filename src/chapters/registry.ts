/**
 * The chapters, loaded on demand: each chapter's code is its own chunk, fetched the first time
 * it is shown, so the first load carries one chapter, not eleven. Titles are known at once: they
 * live in the dictionaries under `chapter.<id>.title`.
 */
import { useEffect, useState } from 'react';
import type { MessageKey } from '../i18n';
import { CHAPTER_IDS, type ChapterId } from '../state/store';
import type { Chapter } from './types';

const LOADERS: { readonly [K in ChapterId]: () => Promise<Chapter> } = {
  complex: () => import('./complex').then((m) => m.complexChapter),
  algebra: () => import('./algebra').then((m) => m.algebraChapter),
  left: () => import('./left').then((m) => m.leftChapter),
  right: () => import('./right').then((m) => m.rightChapter),
  reciprocity: () => import('./reciprocity').then((m) => m.reciprocityChapter),
  frames: () => import('./frames').then((m) => m.framesChapter),
  planes: () => import('./planes').then((m) => m.planesChapter),
  rotation: () => import('./rotation').then((m) => m.rotationChapter),
  unit: () => import('./unit').then((m) => m.unitChapter),
  matrices: () => import('./matrices').then((m) => m.matricesChapter),
  example: () => import('./example').then((m) => m.exampleChapter),
};

const loaded = new Map<ChapterId, Chapter>();
const loading = new Map<ChapterId, Promise<Chapter>>();

/** Loads a chapter's module (once). */
export function loadChapter(id: ChapterId): Promise<Chapter> {
  let promise = loading.get(id);
  if (!promise) {
    promise = LOADERS[id]().then((chapter) => {
      loaded.set(id, chapter);
      return chapter;
    });
    // A failed load (offline before it was cached) may be tried again.
    promise.catch(() => loading.delete(id));
    loading.set(id, promise);
  }
  return promise;
}

/** The message key of a chapter's title, known before its code has loaded. */
export function chapterTitle(id: ChapterId): MessageKey {
  return `chapter.${id}.title` as MessageKey;
}

/** The chapters in the article's order, with the dictionary key of each title. */
export const CHAPTER_LIST: readonly { readonly id: ChapterId; readonly title: MessageKey }[] =
  CHAPTER_IDS.map((id) => ({ id, title: chapterTitle(id) }));

/**
 * The chapter to show for `id`: the loaded module, or, while it loads, the chapter shown before
 * (so the canvas and the panel never blank out), or null at the very start.
 */
export function useChapter(id: ChapterId): { chapter: Chapter | null; error: Error | null } {
  const [state, setState] = useState<{ chapter: Chapter | null; error: Error | null }>(() => ({
    chapter: loaded.get(id) ?? null,
    error: null,
  }));
  useEffect(() => {
    let live = true;
    const ready = loaded.get(id);
    if (ready) {
      setState({ chapter: ready, error: null });
      return;
    }
    loadChapter(id).then(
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
  }, [id]);
  return state;
}
