import { PALETTE } from '../../scene/palette';

/**
 * The unit chapter's colours (their values: src/scene/palette.ts): −q beside q's colour, −q̄ a
 * light ring; the rotation q p q⁻¹ in the product's colour as in the rotation chapter; the
 * products qp and (−q) p in two more. Every object also carries a label: colour is never the
 * only cue.
 */
export const UNIT_COLORS = {
  q: PALETTE.q,
  negQ: PALETTE.negQ,
  /** −q̄ = −q₀ + vec q, over the same point of the ball as q: a light ring, apart from −q. */
  otherSign: PALETTE.trace,
  conj: PALETTE.product,
  qp: PALETTE.unitQp,
  negQp: PALETTE.negQp,
} as const;
