/** TeX pieces of the algebra chapter: vectors and numbers coloured by the term they belong to. */
import { texColor, texNumber } from '../../components/tex';
import type { Vec3 } from '../../quaternion';

/** (x, y, z) with 3 decimals, coloured. */
export function texTerm(v: Vec3, color: string, digits = 3): string {
  return texColor(
    color,
    `(${texNumber(v.x, digits)},\\,${texNumber(v.y, digits)},\\,${texNumber(v.z, digits)})`,
  );
}

/** A number in parentheses when negative, so that "a + (−b)" reads right; coloured. */
export function texSigned(value: number, color: string, digits = 4): string {
  const text = texNumber(value, digits);
  return texColor(color, text.startsWith('-') ? `(${text})` : text);
}

/** x i + y j + z k of a vector with `digits` decimals, coloured. */
export function texImaginary(v: Vec3, color: string, digits = 6): string {
  const term = (value: number, unit: string, first: boolean) => {
    const text = texNumber(Math.abs(value), digits);
    const negative = value < 0 && Number(text) !== 0;
    return `${first ? (negative ? '-' : '') : negative ? ' - ' : ' + '}${text}\\,${unit}`;
  };
  return texColor(color, `${term(v.x, 'i', true)}${term(v.y, 'j', false)}${term(v.z, 'k', false)}`);
}
