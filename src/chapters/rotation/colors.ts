import { PALETTE } from '../../scene/palette';

/**
 * The rotation chapter's colours: the family of the product red, kept apart by lightness and
 * hue, and always with a label too (colour is never the only cue).
 */
export const ROTATION_COLORS = {
  /** The result q p q⁻¹: the product red. */
  qpqInv: PALETTE.product,
  /** The halfway point p q⁻¹: orange. */
  pqInv: '#ffa53d',
  /** q⁻¹ p, which turns by −φ: a pale coral, lighter than the red. */
  qInvP: '#ffc2b3',
  /** q⁻¹ p q, which turns by −2φ: a raspberry, darker and bluer than the red. */
  qInvPq: '#e0559a',
  /** The cone swept by q p q⁻¹: translucent red. */
  cone: PALETTE.product,
  /** The trace of the first step, tinted like p q⁻¹; the second step's is the usual trace. */
  stepOneTrace: '#ffd9a8',
} as const;
