/**
 * The one source of the page's colours, in two palettes, each for a dark and a light theme. The default follows the article's
 * pictures: q green, p blue, the product red, traces light grey. The colour-blind-safe one
 * (`palette=cb`) takes Okabe and Ito's colours (2002): q bluish green, p sky blue, the product
 * vermillion, which people with deuteranopia or protanopia still tell apart (green q against
 * red qp is the pair they cannot). Colour is never the only cue: every object also has a label.
 *
 * Everything names a colour by its role, `PALETTE.q`, which is the CSS custom property
 * `var(--qg-q)`: DOM and SVG use it as it is, and the page writes the chosen palette's values
 * into those properties (paletteProperties), so switching recolours them without a render.
 * three.js materials and KaTeX cannot read CSS, so the scene's building blocks and the formulas
 * turn a role into the chosen palette's value (resolveColor, resolveColors).
 *
 * The light theme (`theme=light`, for white slides and print) has each palette's colours darkened
 * until every one keeps a contrast of at least 4.5:1 against its white background (WCAG's
 * level for text, as labels and formulas are written in these colours; 3:1 would do for lines).
 */

import type { PaletteId, ShownTheme } from '../state/choices';

export { PALETTE_IDS, type PaletteId, type ShownTheme } from '../state/choices';

const STANDARD = {
  q: '#3fcf6a',
  p: '#4f9dff',
  product: '#ff5a52',
  trace: '#f2f2f2',
  path: '#9a9a9a',
  axis: '#8a8f98',
  cylinder: '#3fcf6a',
  background: '#14161b',
  /** The unit sphere's grid. */
  sphere: '#6d7380',
  /** Reciprocity: the arcs of the spherical triangle, a warm yellow. */
  arc: '#e8c15a',
  /** Special frames: the turn being made, and its angle in the formulas. */
  turn: '#ffd54f',
  /** Algebra: u₀v is a stretched v, a lighter blue. */
  u0v: '#9cc7ff',
  /** Algebra: v₀u is a stretched u, a lighter green. */
  v0u: '#9be8b1',
  /** Algebra: [u, v], amber, perpendicular to both. */
  cross: '#ffc24d',
  /** Algebra: −(u, v), the scalar term from the two vector parts. */
  minusDot: '#e3e6ec',
  iPrime: '#ffa36b',
  jPrime: '#c79bff',
  kPrime: '#57d6e4',
  /** Rotation: the halfway point p q⁻¹, orange. */
  pqInv: '#ffa53d',
  /** Rotation: q⁻¹ p, which turns by −φ, a pale coral lighter than the red. */
  qInvP: '#ffc2b3',
  /** Rotation: q⁻¹ p q, which turns by −2φ, a raspberry darker and bluer than the red. */
  qInvPq: '#e0559a',
  /** Rotation: the trace of the first step, tinted like p q⁻¹. */
  stepOneTrace: '#ffd9a8',
  /** Unit quaternions: −q, a yellow-green beside q's green. */
  negQ: '#d4e157',
  /** Unit quaternions: the products qp and (−q) p, two oranges. */
  unitQp: '#ffa53d',
  negQp: '#ffdcae',
} as const;

export type PaletteRole = keyof typeof STANDARD;
export type PaletteValues = { readonly [R in PaletteRole]: string };

/** Okabe–Ito, with lighter tints of its colours where a chapter needs a second shade. */
const COLOUR_BLIND_SAFE: PaletteValues = {
  q: '#009e73',
  p: '#56b4e9',
  product: '#d55e00',
  trace: STANDARD.trace,
  path: STANDARD.path,
  axis: STANDARD.axis,
  cylinder: '#009e73',
  background: STANDARD.background,
  sphere: STANDARD.sphere,
  arc: '#f0e442',
  turn: '#f0e442',
  u0v: '#a6d8f5',
  v0u: '#7fd1b9',
  cross: '#f0e442',
  minusDot: STANDARD.minusDot,
  iPrime: '#e69f00',
  jPrime: '#cc79a7',
  kPrime: '#56b4e9',
  pqInv: '#e69f00',
  qInvP: '#f5c89a',
  qInvPq: '#cc79a7',
  stepOneTrace: '#f5d9a0',
  negQ: '#f0e442',
  unitQp: '#e69f00',
  negQp: '#f5d9a0',
};

/** The article's colours on white: the same hues, darker. */
const STANDARD_LIGHT: PaletteValues = {
  q: '#1a7f37',
  p: '#0b57d0',
  product: '#c62828',
  trace: '#4a4f57',
  path: '#6b7079',
  axis: '#5f6670',
  cylinder: '#1a7f37',
  background: '#ffffff',
  sphere: '#6d737d',
  arc: '#9a6b00',
  turn: '#946200',
  u0v: '#3572b0',
  v0u: '#2e7d5b',
  cross: '#a15c00',
  minusDot: '#3a3f47',
  iPrime: '#c2410c',
  jPrime: '#7b3fc4',
  kPrime: '#0e7c86',
  pqInv: '#b45309',
  qInvP: '#9c4a3c',
  qInvPq: '#b0306f',
  stepOneTrace: '#9a5b13',
  negQ: '#5f7d0a',
  unitQp: '#b45309',
  negQp: '#8a5a1e',
};

/** Okabe–Ito on white: its blue for p, and its other colours darkened to the same contrast. */
const COLOUR_BLIND_SAFE_LIGHT: PaletteValues = {
  ...STANDARD_LIGHT,
  q: '#007a5a',
  p: '#0072b2',
  product: '#b34e00',
  cylinder: '#007a5a',
  arc: '#8f6a00',
  turn: '#8f6a00',
  u0v: '#3572b0',
  v0u: '#2e7d5b',
  cross: '#8f6a00',
  iPrime: '#9a6400',
  jPrime: '#a8507f',
  kPrime: '#0072b2',
  pqInv: '#9a6400',
  qInvP: '#9c4a3c',
  qInvPq: '#a8507f',
  stepOneTrace: '#9a5b13',
  negQ: '#8f6a00',
  unitQp: '#9a6400',
  negQp: '#8a5a1e',
};

/** Each palette's values in the dark theme (the page's first), '#rrggbb' by role. */
export const PALETTES: { readonly [P in PaletteId]: PaletteValues } = {
  default: STANDARD,
  cb: COLOUR_BLIND_SAFE,
};

/** Each palette's values in the light theme. */
export const LIGHT_PALETTES: { readonly [P in PaletteId]: PaletteValues } = {
  default: STANDARD_LIGHT,
  cb: COLOUR_BLIND_SAFE_LIGHT,
};

/** The values of palette `id` in `theme`. */
export function paletteValues(id: PaletteId, theme: ShownTheme = 'dark'): PaletteValues {
  return (theme === 'light' ? LIGHT_PALETTES : PALETTES)[id];
}

const ROLES = Object.keys(STANDARD) as PaletteRole[];

/** Every colour by its role, as the CSS custom property that holds the chosen palette's value. */
export const PALETTE = Object.fromEntries(
  ROLES.map((role) => [role, `var(--qg-${role})`]),
) as unknown as { readonly [R in PaletteRole]: `var(--qg-${R})` };

/**
 * The custom properties of palette `id` in `theme`, as [name, value] pairs for the page's root
 * element.
 */
export function paletteProperties(
  id: PaletteId,
  theme: ShownTheme = 'dark',
): (readonly [string, string])[] {
  const values = paletteValues(id, theme);
  return ROLES.map((role) => [`--qg-${role}`, values[role]] as const);
}

const ROLE_REFERENCE = /var\(--qg-(\w+)\)/g;

/**
 * A colour for three.js: a role (`PALETTE.q`) becomes palette `id`'s value in `theme`; any other
 * colour stays.
 */
export function resolveColor(color: string, id: PaletteId, theme: ShownTheme = 'dark'): string {
  return resolveColors(color, id, theme);
}

/** Text (TeX) with every role in it replaced by palette `id`'s value in `theme`, for KaTeX. */
export function resolveColors(text: string, id: PaletteId, theme: ShownTheme = 'dark'): string {
  const values = paletteValues(id, theme);
  return text.replace(ROLE_REFERENCE, (whole, role: string) =>
    Object.hasOwn(STANDARD, role) ? values[role as PaletteRole] : whole,
  );
}
