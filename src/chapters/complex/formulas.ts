/** Complex numbers written for people and for TeX: "1.0392 + 0.6000i", never "−0". */
import { formatNumber } from '../../components/format';
import { texNumber } from '../../components/tex';
import type { Complex } from '../../quaternion';

const MINUS = '\u2212';

/** re + im i, with a true minus sign. */
export function formatComplex(z: Complex, digits = 4): string {
  const im = formatNumber(z.im, digits);
  const sign = im.startsWith(MINUS) ? MINUS : '+';
  return `${formatNumber(z.re, digits)} ${sign} ${im.replace(MINUS, '')}i`;
}

/** re + im i as TeX. */
export function texComplex(z: Complex, digits = 4): string {
  const im = texNumber(z.im, digits);
  const sign = im.startsWith('-') ? '-' : '+';
  return `${texNumber(z.re, digits)} ${sign} ${im.replace('-', '')}\\,i`;
}
