import type { ComponentType } from 'react';
import type { FlatSceneSpec } from '../components/flatPicture';
import { addMessages, LANGS, loadTexts, type MessageKey } from '../i18n';
import { type ChapterId, installChapters } from '../state/chapters';
import { useStore } from '../state/store';
import { SHARED_PARAMS } from '../state/url';
import type { Chapter, ChapterManifest, ChapterScene } from './manifest';

export interface RegistryOptions<Id extends string> {
  /** The chapter a link without `ch=` opens (after the welcome page): the first, unless named. */
  readonly start?: Id;
  /** The chapter whose 2D figure is shown, without WebGL, for chapters that have none. */
  readonly planesFigure?: Id;
}

export interface ChapterEntry {
  readonly id: ChapterId;
  readonly title: MessageKey;
  /** The label of its tab: the title, or a shorter one. */
  readonly tab: MessageKey;
  readonly short: MessageKey;
}

export interface Registry {
  /** The chapters in reading order, for the navigation. */
  readonly list: readonly ChapterEntry[];
  readonly ids: readonly ChapterId[];
  manifest(id: ChapterId): ChapterManifest;
  /** The message keys of a chapter's title and of its place in the article. */
  title(id: ChapterId): MessageKey;
  /** The message key of the label on a chapter's tab (its title, unless it has a shorter one). */
  tab(id: ChapterId): MessageKey;
  cite(id: ChapterId): MessageKey;
  /** The chapters before and after `id` in reading order. */
  neighbours(id: ChapterId): { readonly previous?: ChapterEntry; readonly next?: ChapterEntry };
  /** The chapter whose text the article's recap (§8) follows. */
  readonly pathEnd: ChapterId | undefined;
  /** Loads a chapter's code and its texts in the current language (once). */
  load(id: ChapterId): Promise<Chapter>;
  /** The chapter, if its code and texts have loaded. */
  loaded(id: ChapterId): Chapter | undefined;
  /**
   * Loads a chapter's 3D scene (once), apart from its panel; undefined for a chapter that has
   * none. Only where WebGL can start: it brings three.js.
   */
  loadScene(id: ChapterId): Promise<ChapterScene | undefined>;
  /** The chapter's 3D scene, if it has loaded. */
  loadedScene(id: ChapterId): ChapterScene | undefined;
  /** The 2D figure shown without WebGL for a chapter that has none of its own. */
  loadPlanesFigure(): Promise<ComponentType | undefined>;
  /** How the chapter's 3D scene is drawn flat without WebGL (undefined: it is not). */
  flat(id: ChapterId): FlatSceneSpec | undefined;
}

const metaKey = (id: string, part: 'title' | 'tab' | 'short' | 'cite') =>
  `chapter.${id}.${part}` as MessageKey;

/**
 * Builds the registry of `manifests` (in reading order): checks that the ids are unique and
 * usable in a link, adds every title to the dictionaries, and installs the ids in the state
 * layer, which reads and writes them in links.
 */
export function buildRegistry<const M extends readonly ChapterManifest[]>(
  manifests: M,
  options: RegistryOptions<M[number]['id']> = {},
): Registry {
  const byId = new Map<string, ChapterManifest>();
  for (const manifest of manifests) {
    if (!/^[a-z][a-z0-9]*$/.test(manifest.id))
      throw new Error(`Chapter id "${manifest.id}" must be lower-case letters and digits.`);
    if (byId.has(manifest.id)) throw new Error(`Two chapters have the id "${manifest.id}".`);
    byId.set(manifest.id, manifest);
    for (const lang of LANGS) {
      const { title, tab, short, cite } = manifest.meta[lang];
      addMessages(lang, {
        [metaKey(manifest.id, 'title')]: title,
        [metaKey(manifest.id, 'tab')]: tab ?? title,
        [metaKey(manifest.id, 'short')]: short,
        [metaKey(manifest.id, 'cite')]: cite,
      });
    }
  }
  const names = new Set(SHARED_PARAMS);
  for (const param of manifests.flatMap((m) => m.state?.params ?? [])) {
    if (names.has(param.name)) throw new Error(`Two link parameters are named "${param.name}".`);
    names.add(param.name);
  }
  const ids = manifests.map((m) => m.id as ChapterId);
  for (const m of manifests)
    if (m.frames && !m.frames.offered.includes(m.frames.opensIn))
      throw new Error(`Chapter "${m.id}" opens in a frame it does not offer.`);
  const ends = manifests.filter((m) => m.endsPath);
  if (ends.length > 1) throw new Error('Only one chapter can end the reading path.');
  const start = (options.start ?? ids[0]) as ChapterId | undefined;
  if (start === undefined || !byId.has(start)) throw new Error('The start chapter is not listed.');
  installChapters(
    ids,
    start,
    manifests.flatMap((m) => (m.state ? [m.state] : [])),
    Object.fromEntries(manifests.flatMap((m) => (m.plays ? [[m.id, m.plays]] : []))),
    Object.fromEntries(manifests.flatMap((m) => (m.frames ? [[m.id, m.frames]] : []))),
  );

  const list: ChapterEntry[] = ids.map((id) => ({
    id,
    title: metaKey(id, 'title'),
    tab: metaKey(id, 'tab'),
    short: metaKey(id, 'short'),
  }));
  const manifest = (id: ChapterId): ChapterManifest => {
    const found = byId.get(id);
    if (!found) throw new Error(`No chapter "${id}" is registered.`);
    return found;
  };
  const loaded = new Map<string, Chapter>();
  const loading = new Map<string, Promise<Chapter>>();
  const load = (id: ChapterId): Promise<Chapter> => {
    let promise = loading.get(id);
    if (!promise) {
      const m = manifest(id);
      promise = Promise.all([m.parts(), loadTexts(id, m.texts, useStore.getState().lang)]).then(
        ([parts]) => {
          const chapter = { ...m, ...parts } as Chapter;
          loaded.set(id, chapter);
          return chapter;
        },
      );
      // A failed load (offline before it was cached) may be tried again.
      promise.catch(() => loading.delete(id));
      loading.set(id, promise);
    }
    return promise;
  };
  const scenes = new Map<string, ChapterScene>();
  const loadingScenes = new Map<string, Promise<ChapterScene | undefined>>();
  const loadScene = (id: ChapterId): Promise<ChapterScene | undefined> => {
    const source = manifest(id).scene;
    if (!source) return Promise.resolve(undefined);
    let promise = loadingScenes.get(id);
    if (!promise) {
      promise = source().then((scene) => {
        scenes.set(id, scene);
        return scene;
      });
      promise.catch(() => loadingScenes.delete(id));
      loadingScenes.set(id, promise);
    }
    return promise;
  };
  return {
    list,
    ids,
    manifest,
    title: (id) => metaKey(id, 'title'),
    tab: (id) => metaKey(id, 'tab'),
    cite: (id) => metaKey(id, 'cite'),
    neighbours(id) {
      const i = ids.indexOf(id);
      return {
        ...(i > 0 ? { previous: list[i - 1] } : {}),
        ...(i >= 0 && i < ids.length - 1 ? { next: list[i + 1] } : {}),
      };
    },
    pathEnd: ends[0]?.id as ChapterId | undefined,
    load,
    loaded: (id) => loaded.get(id),
    loadScene,
    loadedScene: (id) => scenes.get(id),
    loadPlanesFigure: () =>
      options.planesFigure === undefined
        ? Promise.resolve(undefined)
        : load(options.planesFigure as ChapterId).then((c) => c.Figure),
    flat: (id) => manifest(id).flat,
  };
}
