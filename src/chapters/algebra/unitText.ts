/** How a product of units is written, and which rule gives its sign. */
import type { MessageKey } from '../../i18n';
import { type BasisUnit, type SignedUnit, unitProduct } from '../../quaternion';

const MINUS = '\u2212';

/** "k", "−k", "−1". */
export function formatSignedUnit(u: SignedUnit): string {
  return `${u.sign < 0 ? MINUS : ''}${u.unit}`;
}

/** "i · j = k". */
export function formatUnitProduct(a: BasisUnit, b: BasisUnit): string {
  return `${a} · ${b} = ${formatSignedUnit(unitProduct(a, b))}`;
}

const NEXT: Partial<Record<BasisUnit, BasisUnit>> = { i: 'j', j: 'k', k: 'i' };

/** Why the product of a and b has its sign: 1 is neutral, squares are −1, order decides the rest. */
export function signRule(a: BasisUnit, b: BasisUnit): MessageKey {
  if (a === '1' || b === '1') return 'algebra.rule.one';
  if (a === b) return 'algebra.rule.square';
  return NEXT[a] === b ? 'algebra.rule.cyclic' : 'algebra.rule.anticyclic';
}
