/** The keyboard shortcuts of the page, as data: the overlay lists them, the handler runs them. */
import type { MessageKey } from '../i18n';

export interface Shortcut {
  /** `KeyboardEvent.key` values that trigger it. */
  readonly keys: readonly string[];
  /** How the keys are shown. */
  readonly label: string;
  readonly what: MessageKey;
}

export const SHORTCUTS: readonly Shortcut[] = [
  { keys: [' '], label: 'Space', what: 'keys.play' },
  { keys: ['ArrowRight', 'ArrowLeft'], label: '← →', what: 'keys.step' },
  { keys: ['PageDown', 'PageUp'], label: 'PgDn PgUp', what: 'keys.sequence' },
  { keys: [']', '['], label: '[ ]', what: 'keys.chapter' },
  { keys: ['r', 'R'], label: 'R', what: 'keys.reset' },
  { keys: ['v', 'V'], label: 'V', what: 'keys.view' },
  { keys: ['c', 'C'], label: 'C', what: 'keys.clear' },
  { keys: ['l', 'L'], label: 'L', what: 'keys.language' },
  { keys: ['p', 'P'], label: 'P', what: 'keys.present' },
  { keys: ['?'], label: '?', what: 'keys.help' },
  { keys: ['Escape'], label: 'Esc', what: 'keys.escape' },
];
