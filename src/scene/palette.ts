/**
 * Colours follow the article's pictures: q green, p blue, the product red, traces light grey.
 * Colour is never the only cue: every object also carries a label.
 */
export const PALETTE = {
  q: '#3fcf6a',
  p: '#4f9dff',
  product: '#ff5a52',
  trace: '#f2f2f2',
  path: '#9a9a9a',
  axis: '#8a8f98',
  cylinder: '#3fcf6a',
  background: '#14161b',
} as const;
