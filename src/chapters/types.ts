import type { ComponentType } from 'react';
import type { MessageKey } from '../i18n';
import type { AngleId, ChapterId } from '../state/store';

/** A chapter names its figure, its controls, its readouts and its texts (STYLE.md). */
export interface Chapter {
  readonly id: ChapterId;
  readonly title: MessageKey;
  /** A few words for the navigation's tooltip. */
  readonly short: MessageKey;
  /** Where in the article this chapter comes from, e.g. "§6, (6.16)–(6.18)". */
  readonly cite: MessageKey;
  /** The text alternative of the figure: what it shows. */
  readonly sceneAlt: MessageKey;
  /** The angle that Space plays and the arrow keys step (φ unless the chapter says otherwise). */
  readonly mainAngle?: AngleId;
  /** The 3D scene, drawn inside the page's one canvas (absent for 2D chapters). */
  readonly Scene?: ComponentType;
  /** A DOM or SVG figure: beside the 3D scene, or alone when there is no Scene. */
  readonly Figure?: ComponentType;
  readonly Controls: ComponentType;
  readonly Readouts: ComponentType;
  /** The explanation: what to try, what to notice, why (with formulas). */
  readonly Text: ComponentType;
}
