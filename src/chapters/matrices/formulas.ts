/** Matrices as KaTeX pmatrix, every entry coloured by the object the matrix belongs to. */
import { texColor, texNumber } from '../../components/tex';
import {
  BASIS_UNITS,
  basisQuat,
  type Complex,
  type ComponentOrder,
  toReal4,
  type Vec3,
} from '../../quaternion';
import { inOrder } from './model';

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

/** A component's name as a subscript: the article's q₀…q₃ w-first, q_w…q_z (by name) w-last. */
const SUBSCRIPTS: Readonly<Record<ComponentOrder, readonly string[]>> = {
  wxyz: ['0', '1', '2', '3'],
  xyzw: ['w', 'x', 'y', 'z'],
};

/** The subscripts of the four components as `order` lays them out. */
function subscriptsIn(order: ComponentOrder): readonly string[] {
  return order === 'wxyz' ? SUBSCRIPTS.wxyz : ['x', 'y', 'z', 'w'];
}

/**
 * The 4×4 real form (6.6) of q in letters, its rows and columns in `order`. Each entry is read
 * from the core's toReal4 of the units 1, i, j, k (entry = ± the one component it depends on),
 * laid out by the same inOrder as the numbers, so letters and numbers cannot disagree.
 */
export function texRealForm(order: ComponentOrder, name = 'q'): string {
  const parts = BASIS_UNITS.map((u) => inOrder(toReal4(basisQuat(u)), order));
  const names = SUBSCRIPTS[order];
  const entry = (r: 0 | 1 | 2 | 3, c: 0 | 1 | 2 | 3) => {
    const k = parts.findIndex((m) => m[r][c] !== 0);
    return `${(parts[k]?.[r][c] ?? 0) < 0 ? '-' : ''}${name}_${names[k] ?? ''}`;
  };
  const rows = ([0, 1, 2, 3] as const).map((r) =>
    ([0, 1, 2, 3] as const).map((c) => entry(r, c)).join(' & '),
  );
  return `\\begin{pmatrix} ${rows.join(' \\\\ ')} \\end{pmatrix}`;
}

/**
 * The 4×4 form acting on labelled columns in `order`: (product)_x … = q (p_x …)ᵀ, with
 * `product` the name of the result (qp, or p ⊗ q under JPL).
 */
export function texRealAction(order: ComponentOrder, product: string): string {
  const names = subscriptsIn(order);
  const column = (entries: readonly string[]) =>
    `\\begin{pmatrix} ${entries.join(' \\\\ ')} \\end{pmatrix}`;
  return `${column(names.map((n) => `(${product})_${n}`))} = q\\,${column(names.map((n) => `p_${n}`))}`;
}

/** TeX that names components q₀…q₃ (and p₀…p₃) by position, rewritten to q_w…q_z for `order`. */
export function texNamedComponents(tex: string, order: ComponentOrder): string {
  if (order === 'wxyz') return tex;
  return tex.replace(/([qp])_([0-3])/g, (_m, letter: string, index: string) => {
    return `${letter}_${SUBSCRIPTS.xyzw[Number(index)] ?? index}`;
  });
}
