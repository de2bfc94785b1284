/**
 * The library that "Copy as code" writes for: the reader's own setting, the same in every
 * chapter, remembered across visits where storage allows (like the theme), and not in the link.
 */
import { create } from 'zustand';
import { SNIPPET_LIBRARIES, type SnippetLibrary } from '../quaternion';
import { isOneOf } from './params';
import { noteStorageBlocked } from './status';

const CODE_LIBRARY_KEY = 'quaternion-geometry.codeLibrary';
export const DEFAULT_CODE_LIBRARY: SnippetLibrary = 'three';

/** The library chosen on an earlier visit, if storage allows it to be read. */
export function rememberedCodeLibrary(): SnippetLibrary | undefined {
  try {
    const value = window.localStorage.getItem(CODE_LIBRARY_KEY);
    return value !== null && isOneOf(SNIPPET_LIBRARIES, value) ? value : undefined;
  } catch {
    return undefined; // storage can be blocked (private mode, sandboxed iframes), or no window
  }
}

export const useCodeLibrary = create<{ readonly library: SnippetLibrary }>()(() => ({
  library: rememberedCodeLibrary() ?? DEFAULT_CODE_LIBRARY,
}));

/** The reader picks a library: every chapter's snippet uses it, and the next visit too. */
export function chooseCodeLibrary(library: SnippetLibrary): void {
  useCodeLibrary.setState({ library });
  try {
    window.localStorage.setItem(CODE_LIBRARY_KEY, library);
  } catch {
    noteStorageBlocked(); // the library is used, only not remembered
  }
}
