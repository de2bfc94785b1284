import type { ComponentType } from 'react';
import type { MessageKey } from '../i18n';
import type { ChapterId } from '../state/store';

/** A chapter names its scene, its controls, its readouts and its texts (STYLE.md). */
export interface Chapter {
  readonly id: ChapterId;
  readonly title: MessageKey;
  readonly short: MessageKey;
  /** Where in the article this chapter comes from. */
  readonly cite: MessageKey;
  /** The text alternative of the 3D picture. */
  readonly sceneAlt: MessageKey;
  readonly Scene: ComponentType;
  readonly Controls: ComponentType;
  readonly Readouts: ComponentType;
  readonly Text: ComponentType;
}
