/**
 * How numbers are written for people: a true minus sign, fixed decimals, never "−0" or NaN, and
 * the decimal separator of the language, a comma in Russian ("0,7660") and a point in English.
 * Each formatter takes the language, by default the page's. TeX is built with points
 * (tex.ts) and given the page's separator as it is typeset (localizeTex); the link always
 * writes points (state/params.ts).
 */
import type { Lang } from '../i18n';
import { type Quat, radToDeg, wrapAngle } from '../quaternion';
import { useStore } from '../state/store';

const MINUS = '\u2212';

/** The page's language now: what the formatters write in when they are given none. */
function pageLang(): Lang {
  return useStore.getState().lang;
}

/** `text` (digits with decimal points) with the decimal separator of `lang`. */
export function withDecimalSeparator(text: string, lang: Lang): string {
  return lang === 'ru' ? text.replace(/(\d)\.(?=\d)/g, '$1,') : text;
}

/** A number to `digits` decimals with a point and a "-" (for TeX); a non-finite value is "—". */
export function plainNumber(value: number, digits = 4): string {
  if (!Number.isFinite(value)) return '—';
  const fixed = Math.abs(value).toFixed(digits);
  const isZero = Number(fixed) === 0;
  return value < 0 && !isZero ? `-${fixed}` : fixed;
}

/** A number to `digits` decimals with a Unicode minus; a non-finite value shows as "—". */
export function formatNumber(value: number, digits = 4, lang = pageLang()): string {
  return withDecimalSeparator(plainNumber(value, digits), lang).replace('-', MINUS);
}

/** An angle in radians, shown in degrees as it is (2φ may be 360°). */
export function formatDegrees(rad: number, digits = 1, lang = pageLang()): string {
  return `${formatNumber((rad * 180) / Math.PI, digits, lang)}°`;
}

/**
 * A wrapped angle (φ, θ, an argument) as it is shown: `rad` wrapped into (−π, π], and moved to
 * just above +π when it rounds to −180 at `digits` decimals, since the link's wrap is
 * (−180°, 180°] and a reopened link must show the same. Twice it is the 2φ shown beside φ.
 * A non-finite angle is returned as it is.
 */
export function shownAngle(rad: number, digits = 1): number {
  if (!Number.isFinite(rad)) return rad;
  const wrapped = wrapAngle(rad);
  return Number(radToDeg(wrapped).toFixed(digits)) === -180 ? wrapped + 2 * Math.PI : wrapped;
}

/** A wrapped angle in degrees rounded to `digits`, in (−180, 180] (shownAngle); never −0. */
export function angleDegrees(rad: number, digits = 1): number {
  const rounded = Number(radToDeg(shownAngle(rad, digits)).toFixed(digits));
  return rounded === 0 ? 0 : rounded;
}

/** A wrapped angle (φ, θ, an argument) in radians, shown in degrees in (−180°, 180°]. */
export function formatAngle(rad: number, digits = 1, lang = pageLang()): string {
  if (!Number.isFinite(rad)) return '—';
  return formatDegrees(shownAngle(rad, digits), digits, lang);
}

/** q written w-first, as a person reads it: "0.7660 + 0.1234i − 0.5000j + 0.0000k". */
export function formatQuat(q: Quat, digits = 4, lang = pageLang()): string {
  const term = (value: number, unit: string) => {
    const text = formatNumber(value, digits, lang);
    return text.startsWith(MINUS) ? ` ${MINUS} ${text.slice(1)}${unit}` : ` + ${text}${unit}`;
  };
  return `${formatNumber(q.w, digits, lang)}${term(q.x, 'i')}${term(q.y, 'j')}${term(q.z, 'k')}`;
}

/**
 * Numbers as a tuple, "(0.1234, −0.5000)": in Russian, where the comma is the decimal sign,
 * they are parted by semicolons, "(0,1234; −0,5000)".
 */
export function formatTuple(values: readonly number[], digits = 4, lang = pageLang()): string {
  const parts = values.map((v) => formatNumber(v, digits, lang));
  return `(${parts.join(lang === 'ru' ? '; ' : ', ')})`;
}
