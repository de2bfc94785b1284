import { PALETTE } from '../../scene/palette';

/**
 * The double-cover chapter's colours (their values: src/scene/palette.ts): q and its circle in
 * q's colour, −q beside it, the belt's two sides in two strong colours (red and blue) so that
 * a twist shows, the ball's loop in the arcs' colour. Every object also carries a label or a line of the
 * text alternative: colour is never the only cue.
 */
export const COVER_COLORS = {
  q: PALETTE.q,
  negQ: PALETTE.negQ,
  beltFront: PALETTE.product,
  beltBack: PALETTE.p,
  loop: PALETTE.arc,
  axis: PALETTE.q,
} as const;
