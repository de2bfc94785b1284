import { PALETTE } from '../../scene/palette';

/**
 * The unit chapter's colours (their values: src/scene/palette.ts): −q beside q's colour; the
 * rotation q p q⁻¹ in the product's colour as in the rotation chapter; the products qp and
 * (−q) p in two more. Every object also carries a label: colour is never the only cue.
 */
export const UNIT_COLORS = {
  q: PALETTE.q,
  negQ: PALETTE.negQ,
  conj: PALETTE.product,
  qp: PALETTE.unitQp,
  negQp: PALETTE.negQp,
} as const;
