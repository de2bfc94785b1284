/** The example's numbers to 6 decimals, as text and as coloured TeX. */
import { formatNumber, formatQuat } from '../../components/format';
import { texColor, texNumber, texQuat } from '../../components/tex';
import type { Quat, Vec3 } from '../../quaternion';

export const DIGITS = 6;
const MINUS = '\u2212';

/** A pure quaternion x i + y j + z k, without its zero scalar part. */
export function formatPure(q: Quat): string {
  const term = (value: number, unit: string, first: boolean) => {
    const text = formatNumber(value, DIGITS);
    const negative = text.startsWith(MINUS);
    const body = `${negative ? text.slice(1) : text}${unit}`;
    if (first) return negative ? `${MINUS}${body}` : body;
    return negative ? ` ${MINUS} ${body}` : ` + ${body}`;
  };
  return `${term(q.x, 'i', true)}${term(q.y, 'j', false)}${term(q.z, 'k', false)}`;
}

/** q to 6 decimals, w-first. */
export function formatFull(q: Quat): string {
  return formatQuat(q, DIGITS);
}

/** A pure quaternion as coloured TeX. */
export function texPure(q: Quat, color: string): string {
  const term = (value: number, unit: string, first: boolean) => {
    const text = texNumber(Math.abs(value), DIGITS);
    const negative = value < 0 && Number(text) !== 0;
    if (first) return `${negative ? '-' : ''}${text}\\,${unit}`;
    return ` ${negative ? '-' : '+'} ${text}\\,${unit}`;
  };
  return texColor(color, `${term(q.x, 'i', true)}${term(q.y, 'j', false)}${term(q.z, 'k', false)}`);
}

/** A quaternion as coloured TeX, 6 decimals. */
export function texFull(q: Quat, color: string): string {
  return texColor(color, texQuat(q, DIGITS));
}

/** A vector as TeX (x, y, z) to 6 decimals. */
export function texVec6(v: Vec3, color: string): string {
  return texColor(
    color,
    `(${texNumber(v.x, DIGITS)},\\ ${texNumber(v.y, DIGITS)},\\ ${texNumber(v.z, DIGITS)})`,
  );
}
