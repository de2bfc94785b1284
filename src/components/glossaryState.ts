/**
 * When a glossary term's definition is open. Hover (a mouse only) and keyboard focus open it
 * while they last; a tap or click pins it open, and a second one closes it; Escape closes it
 * until the next hover or focus; leaving by focus, or pressing outside, unpins it.
 */
export interface TermState {
  readonly hover: boolean;
  readonly focus: boolean;
  readonly pinned: boolean;
  /** Closed by Escape or a second tap, even while hovered or focused. */
  readonly dismissed: boolean;
}

export type TermEvent =
  | 'hoverIn'
  | 'hoverOut'
  | 'focusIn'
  | 'focusOut'
  | 'tap'
  | 'escape'
  | 'outside';

export const TERM_CLOSED: TermState = {
  hover: false,
  focus: false,
  pinned: false,
  dismissed: false,
};

/** Whether the definition is shown. */
export function isTermOpen(s: TermState): boolean {
  return !s.dismissed && (s.hover || s.focus || s.pinned);
}

/** The state after one event. */
export function termReducer(s: TermState, event: TermEvent): TermState {
  switch (event) {
    case 'hoverIn':
      return { ...s, hover: true, dismissed: false };
    case 'hoverOut':
      return { ...s, hover: false };
    case 'focusIn':
      return { ...s, focus: true, dismissed: false };
    case 'focusOut':
      return { ...s, focus: false, pinned: false, dismissed: false };
    case 'tap':
      return s.pinned
        ? { ...s, pinned: false, dismissed: true }
        : { ...s, pinned: true, dismissed: false };
    case 'escape':
      return { ...s, pinned: false, dismissed: true };
    case 'outside':
      return { ...s, pinned: false, hover: false };
  }
}
