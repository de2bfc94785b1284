/** How numbers are written for people: a true minus sign, fixed decimals, never "−0" or NaN. */
import type { Quat } from '../quaternion';

const MINUS = '\u2212';

/** A number to `digits` decimals with a Unicode minus; a non-finite value shows as "—". */
export function formatNumber(value: number, digits = 4): string {
  if (!Number.isFinite(value)) return '—';
  const fixed = Math.abs(value).toFixed(digits);
  const isZero = Number(fixed) === 0;
  return value < 0 && !isZero ? `${MINUS}${fixed}` : fixed;
}

/** An angle in radians, shown in degrees. */
export function formatDegrees(rad: number, digits = 1): string {
  return `${formatNumber((rad * 180) / Math.PI, digits)}°`;
}

/** q written w-first, as a person reads it: "0.7660 + 0.1234i − 0.5000j + 0.0000k". */
export function formatQuat(q: Quat, digits = 4): string {
  const term = (value: number, unit: string) => {
    const text = formatNumber(value, digits);
    return text.startsWith(MINUS) ? ` ${MINUS} ${text.slice(1)}${unit}` : ` + ${text}${unit}`;
  };
  return `${formatNumber(q.w, digits)}${term(q.x, 'i')}${term(q.y, 'j')}${term(q.z, 'k')}`;
}
