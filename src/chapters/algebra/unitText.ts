/** How a product of units is written, and which rule gives its sign. */
import type { MessageKey } from '../../i18n';
import {
  type BasisUnit,
  type ProductConvention,
  type SignedUnit,
  unitProductIn,
} from '../../quaternion';

const MINUS = '\u2212';

/** "k", "−k", "−1". */
export function formatSignedUnit(u: SignedUnit): string {
  return `${u.sign < 0 ? MINUS : ''}${u.unit}`;
}

/** "i · j = k" in Hamilton's table, "i ⊗ j = −k" in JPL's. */
export function formatUnitProduct(
  a: BasisUnit,
  b: BasisUnit,
  convention: ProductConvention = 'hamilton',
): string {
  const times = convention === 'jpl' ? '⊗' : '·';
  return `${a} ${times} ${b} = ${formatSignedUnit(unitProductIn(a, b, convention))}`;
}

const NEXT: Partial<Record<BasisUnit, BasisUnit>> = { i: 'j', j: 'k', k: 'i' };

/**
 * Why the product of a and b has its sign: 1 is neutral, squares are −1, order decides the rest
 * (along the cycle i → j → k → i plus in Hamilton's table, minus in JPL's).
 */
export function signRule(
  a: BasisUnit,
  b: BasisUnit,
  convention: ProductConvention = 'hamilton',
): MessageKey {
  if (a === '1' || b === '1') return 'algebra.rule.one';
  if (a === b) return 'algebra.rule.square';
  const cyclic = NEXT[a] === b;
  if (convention === 'jpl') return cyclic ? 'algebra.rule.cyclicJpl' : 'algebra.rule.anticyclicJpl';
  return cyclic ? 'algebra.rule.cyclic' : 'algebra.rule.anticyclic';
}
