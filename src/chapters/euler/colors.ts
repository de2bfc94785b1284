import { PALETTE } from '../../scene/palette';
import type { AxisLetter } from './model';

/**
 * A ring's colour by the axis it turns about: x red, y green, z blue, the usual colours of the
 * axes (taken from the palette's product, q and p, which the colour-blind-safe palette keeps
 * apart). The two rings that line up at the lock turn the palette's highlight.
 */
export const AXIS_COLORS: Readonly<Record<AxisLetter, string>> = {
  X: PALETTE.product,
  Y: PALETTE.q,
  Z: PALETTE.p,
};

export const LOCK_COLOR = PALETTE.turn;

/** The symbols of the three angles, in the order of the letters. */
export const ANGLE_SYMBOLS = ['α', 'β', 'γ'] as const;
