/**
 * What a chapter declares about itself (its folder's index.ts). The registry builds the
 * navigation, the pager, the dictionaries, the link's chapter ids and the no-WebGL picture from
 * these manifests; nothing outside a chapter's folder names the chapter.
 */
import type { ComponentType } from 'react';
import type { FlatSceneSpec } from '../components/flatPicture';
import type { Lang, MessageKey, TextSource } from '../i18n';
import type { ChapterFraming } from '../scene/framing';
import type { ChapterFrames, ChapterId } from '../state/chapters';
import type { AnySlice } from '../state/slices';
import type { AngleId } from '../state/store';

/**
 * A chapter's 3D scene, loaded apart from its panel (`ChapterManifest.scene`): it needs three.js
 * and react-three-fiber, most of the page's code, and the panel does not wait for them.
 */
export interface ChapterScene {
  /** Drawn inside the page's one canvas. */
  readonly Scene: ComponentType;
  /** What the scene's view must show, from which its camera is placed (scene/framing.ts). */
  readonly framing?: ChapterFraming;
}

/**
 * The panel's parts of a chapter (and its DOM or SVG figure), loaded the first time it is shown.
 * Nothing here may import three.js: the build fails if it does (build/chapterPreload.ts).
 */
export interface ChapterParts {
  /** A DOM or SVG figure: beside the 3D scene, or alone when the chapter has none. */
  readonly Figure?: ComponentType;
  readonly Controls: ComponentType;
  /**
   * On a phone, the one control shown beside the figure while the others are folded away (by
   * default the main angle's slider and play, where the chapter plays it).
   */
  readonly Compact?: ComponentType;
  readonly Readouts: ComponentType;
  /** The explanation: what to try, what to notice, why (with formulas). */
  readonly Text: ComponentType;
  /**
   * The 3D picture drawn flat in SVG for a browser without WebGL, where the manifest's `flat`
   * (q, p and the product as arrows) would not show what the scene shows.
   */
  readonly FlatScene?: ComponentType;
}

/** The words known before a chapter's code has loaded: the navigation shows them. */
export interface ChapterMeta {
  readonly title: string;
  /** The label of the chapter's tab, where the title is too long for the row of tabs. */
  readonly tab?: string;
  /** A few words for the navigation's tooltip. */
  readonly short: string;
  /** Where in the article this chapter comes from, e.g. "§6, (6.16)–(6.18)". */
  readonly cite: string;
}

export interface ChapterManifest<Id extends string = string> {
  readonly id: Id;
  readonly meta: { readonly [L in Lang]: ChapterMeta };
  /** The chapter's own texts, in each language (loaded with the chapter). */
  readonly texts: TextSource;
  /** The text alternative of the figure: what it shows. */
  readonly sceneAlt: MessageKey;
  /** The text alternative under the passive sense, for a chapter that `follows` it. */
  readonly sceneAltPassive?: MessageKey;
  /** The angle that Space plays and the arrow keys step (φ unless the chapter says otherwise). */
  readonly mainAngle?: AngleId;
  /**
   * The angles its controls play and pause (both unless it says less). On opening the chapter
   * any other playing angle is paused, and it does not start there: nothing plays unseen.
   */
  readonly plays?: readonly AngleId[];
  readonly parts: () => Promise<ChapterParts>;
  /** Its 3D scene (its folder's scene.ts); absent for a 2D chapter. */
  readonly scene?: () => Promise<ChapterScene>;
  /** The 3D picture drawn flat for a browser without WebGL (chapters with a scene). */
  readonly flat?: FlatSceneSpec;
  /**
   * The frames its scene offers (its switch shows them in this order) and the one it opens in;
   * absent for a chapter without a frame choice. The link writes the frame unless it is `opensIn`.
   */
  readonly frames?: ChapterFrames;
  /** The chapter's own choices, kept in the store and the link (its folder's state.ts). */
  readonly state?: AnySlice;
  /**
   * The reader's conventions that the chapter follows beyond the order of the numbers and the
   * names of products (which every chapter follows): `product`, its formulas are written in
   * JPL's product when that is chosen; `sense`, its picture turns the frame when passive is.
   */
  readonly follows?: readonly ('product' | 'sense')[];
  /** The reading path ends here: the article's recap (§8) follows this chapter's text. */
  readonly endsPath?: boolean;
}

/** Declares a chapter (the default export of its index.ts); keeps the literal id in the type. */
export function defineChapter<const Id extends string>(
  manifest: ChapterManifest<Id>,
): ChapterManifest<Id> {
  return manifest;
}

/** A chapter whose panel has loaded: its manifest and its parts (its scene loads apart). */
export type Chapter = ChapterManifest<ChapterId> & ChapterParts;
