import { PALETTE } from '../../scene/palette';

/**
 * The unit chapter's colours. −q is a yellow-green beside q's green; the rotation q p q⁻¹ is
 * the product red as in the rotation chapter; the products qp and (−q) p are two oranges.
 * Every object also carries a label: colour is never the only cue.
 */
export const UNIT_COLORS = {
  q: PALETTE.q,
  negQ: '#d4e157',
  conj: PALETTE.product,
  qp: '#ffa53d',
  negQp: '#ffdcae',
} as const;
