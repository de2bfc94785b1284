import { PALETTE } from '../../scene/palette';

/**
 * The arcs of the spherical triangle, apart from q, p, the product and the grey traces. The arcs
 * join the labelled arrows' directions, and the readout of the triangle's sides carries the same
 * colour as a legend.
 */
export const ARC_COLOR = PALETTE.arc;
