/**
 * The arcs of the spherical triangle: a warm yellow, apart from q green, p blue, the product red
 * and the grey traces. The arcs join the labelled arrows' directions, and the readout of the
 * triangle's sides carries the same colour as a legend.
 * (It belongs in src/scene/palette.ts as `arc` once that file can be changed.)
 */
export const ARC_COLOR = '#e8c15a';
