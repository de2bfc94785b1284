/** Matrices as KaTeX pmatrix, every entry coloured by the object the matrix belongs to. */
import { texColor, texNumber } from '../../components/tex';
import type { Complex, Vec3 } from '../../quaternion';

/** A real matrix; `digits` decimals. */
export function texRealMatrix(rows: readonly (readonly number[])[], color: string, digits = 4) {
  const body = rows.map((row) => row.map((x) => texNumber(x, digits)).join(' & ')).join(' \\\\ ');
  return texColor(color, `\\begin{pmatrix} ${body} \\end{pmatrix}`);
}

/** a + bi as TeX, compact. */
export function texComplexEntry(z: Complex, digits = 3): string {
  const im = texNumber(Math.abs(z.im), digits);
  const negative = z.im < 0 && Number(im) !== 0;
  return `${texNumber(z.re, digits)} ${negative ? '-' : '+'} ${im}\\,i`;
}

/** A complex matrix. */
export function texComplexMatrix(rows: readonly (readonly Complex[])[], color: string, digits = 3) {
  const body = rows
    .map((row) => row.map((z) => texComplexEntry(z, digits)).join(' & '))
    .join(' \\\\ ');
  return texColor(color, `\\begin{pmatrix} ${body} \\end{pmatrix}`);
}

/** A column vector. */
export function texColumn(v: Vec3, color: string, digits = 4) {
  return texRealMatrix([[v.x], [v.y], [v.z]], color, digits);
}
