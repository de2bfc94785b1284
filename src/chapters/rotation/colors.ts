import { PALETTE } from '../../scene/palette';

/**
 * The rotation chapter's colours (their values: src/scene/palette.ts): the family of the
 * product's colour, kept apart by lightness and hue, and always with a label too (colour is
 * never the only cue).
 */
export const ROTATION_COLORS = {
  /** The result q p q⁻¹: the product's colour. */
  qpqInv: PALETTE.product,
  /** The halfway point p q⁻¹. */
  pqInv: PALETTE.pqInv,
  /** q⁻¹ p, which turns by −φ. */
  qInvP: PALETTE.qInvP,
  /** q⁻¹ p q, which turns by −2φ. */
  qInvPq: PALETTE.qInvPq,
  /** The cone swept by q p q⁻¹: translucent, in the product's colour. */
  cone: PALETTE.product,
  /** The trace of the first step, tinted like p q⁻¹; the second step's is the usual trace. */
  stepOneTrace: PALETTE.stepOneTrace,
  /** The frame turned by q (the passive sense): x′, y′, z′ in the turned-basis colours. */
  xPrime: PALETTE.iPrime,
  yPrime: PALETTE.jPrime,
  zPrime: PALETTE.kPrime,
} as const;
