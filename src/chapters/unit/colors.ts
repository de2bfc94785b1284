import { PALETTE } from '../../scene/palette';

/**
 * The unit chapter's colours. −q is a yellow-green beside q's green, −q̄ a light grey ring; the rotation q p q⁻¹ is
 * the product red as in the rotation chapter; the products qp and (−q) p are two oranges.
 * Every object also carries a label: colour is never the only cue.
 */
export const UNIT_COLORS = {
  q: PALETTE.q,
  negQ: '#d4e157',
  /** −q̄ = −q₀ + vec q, over the same point of the ball as q: a light ring, apart from −q. */
  otherSign: PALETTE.trace,
  conj: PALETTE.product,
  qp: '#ffa53d',
  negQp: '#ffdcae',
} as const;
