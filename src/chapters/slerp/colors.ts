import { PALETTE } from '../../scene/palette';

/**
 * The slerp chapter's colours (their values: src/scene/palette.ts): q₀ in q's green, q₁ in p's
 * blue, slerp in the product's red (the long way fainter), nlerp in the arcs' yellow and the
 * Euler blend in j′'s violet. Every path also carries a label and a line of the text
 * alternative, and the plot's curves are dashed differently: colour is never the only cue.
 */
export const SLERP_COLORS = {
  q0: PALETTE.q,
  q1: PALETTE.p,
  short: PALETTE.product,
  long: PALETTE.product,
  nlerp: PALETTE.arc,
  euler: PALETTE.jPrime,
} as const;
