/**
 * Tiny numbers in scientific notation, such as a difference of rounding: "2.2 × 10⁻¹⁶" for
 * people and "2.2 \times 10^{-16}" for TeX, or "0" when exact.
 */
import { useStore } from '../state/store';
import { withDecimalSeparator } from './format';

const SUPERSCRIPT: Record<string, string> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

/**
 * x in scientific notation with `digits` decimals of the mantissa, with the decimal separator
 * of `lang` (by default the page's); "—" when not finite.
 */
export function formatSci(x: number, digits = 1, lang = useStore.getState().lang): string {
  if (!Number.isFinite(x)) return '—';
  if (x === 0) return '0';
  const [mantissa = '', exponent = ''] = x.toExponential(digits).split('e');
  const exp = String(Number(exponent));
  const sup = [...exp].map((c) => SUPERSCRIPT[c] ?? c).join('');
  return `${withDecimalSeparator(mantissa, lang).replace('-', '\u2212')} × 10${sup}`;
}

/** The same as TeX: 2.2 \times 10^{-16}. */
export function texSci(x: number, digits = 1): string {
  if (!Number.isFinite(x)) return '\\text{—}';
  if (x === 0) return '0';
  const [mantissa = '', exponent = ''] = x.toExponential(digits).split('e');
  return `${mantissa} \\times 10^{${Number(exponent)}}`;
}
