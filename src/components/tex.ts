/** Building TeX for live formulas: numbers substituted and coloured by the object they belong to. */
import type { Lang } from '../i18n';
import type { Quat, Vec3 } from '../quaternion';
import { resolveColors } from '../scene/palette';
import type { PaletteId, ShownTheme } from '../state/choices';
import { plainNumber, shownAngle } from './format';

/**
 * A number in TeX, 4 decimals by default, with a decimal point whatever the language: the
 * formula gets the page's separator as it is typeset (localizeTex).
 */
export function texNumber(value: number, digits = 4): string {
  return plainNumber(value, digits);
}

/**
 * TeX with the decimal separator of `lang`: in Russian each decimal point between digits
 * becomes `{,}`, a comma that TeX sets as part of the number, with no space after it. A comma
 * that separates (a vector's components, a list) is not touched.
 */
export function localizeTex(tex: string, lang: Lang): string {
  return lang === 'ru' ? tex.replace(/(\d)\.(?=\d)/g, '$1{,}') : tex;
}

/**
 * The TeX that KaTeX typesets for `tex`: its colours (roles, PALETTE.q) as palette `palette`'s
 * values in `theme`, and its numbers with the decimal separator of `lang`.
 */
export function pageTex(
  tex: string,
  palette: PaletteId,
  lang: Lang,
  theme: ShownTheme = 'dark',
): string {
  return localizeTex(resolveColors(tex, palette, theme), lang);
}

/** \textcolor{color}{body}; `color` is a role of the palette (PALETTE.q) or a '#rrggbb'. */
export function texColor(color: string, body: string): string {
  return `\\textcolor{${color}}{${body}}`;
}

/** A quaternion w-first as TeX: 0.7660 - 0.1234i + … . */
export function texQuat(q: Quat, digits = 4): string {
  const term = (value: number, unit: string) => {
    const text = texNumber(Math.abs(value), digits);
    const sign = value < 0 && Number(text) !== 0 ? '-' : '+';
    return ` ${sign} ${text}\\,${unit}`;
  };
  return `${texNumber(q.w, digits)}${term(q.x, 'i')}${term(q.y, 'j')}${term(q.z, 'k')}`;
}

/** A vector as a TeX column-free triple (x, y, z). */
export function texVec(v: Vec3, digits = 3): string {
  return `(${texNumber(v.x, digits)},\\ ${texNumber(v.y, digits)},\\ ${texNumber(v.z, digits)})`;
}

/** An angle in degrees as TeX. */
export function texDegrees(rad: number, digits = 1): string {
  return `${texNumber((rad * 180) / Math.PI, digits)}^\\circ`;
}

/**
 * A part of the 2+2 split in polar form, r e^{k·angle}, in `paint`; just 0 when its angle is
 * null (the part counts as 0, ZERO_PART): then it has no angle to show. `angle` is a TeX
 * exponent body, or a function of the angle that writes one.
 */
export function texPolarPart(
  modulus: number,
  angle: number | null,
  paint: (body: string) => string,
  digits = 4,
  exponent: (angle: number) => string = (a) => paint(texAngle(a)),
): string {
  if (angle === null) return paint('0');
  return `${paint(texNumber(modulus, digits))},e^{k,${exponent(angle)}}`;
}

/** A wrapped angle (φ, θ, an argument) in degrees as TeX, in (−180°, 180°] as shown (shownAngle). */
export function texAngle(rad: number, digits = 1): string {
  return texDegrees(shownAngle(rad, digits), digits);
}
