/**
 * The products of the chapter as factors in Hamilton's order, and their names in the reader's
 * product convention: JPL writes Hamilton's `a b` as `b ⊗ a` (DESIGN.md, item 14).
 */
import { jplProduct } from '../../components/QuatReadout';
import type { RowId } from './model';

/** Each product's factors, as Hamilton's product writes them. */
export const FACTORS: { readonly [K in Exclude<RowId, 'p'>]: readonly string[] } = {
  pqInv: ['p', 'q⁻¹'],
  qpqInv: ['q', 'p', 'q⁻¹'],
  qInvP: ['q⁻¹', 'p'],
  qInvPq: ['q⁻¹', 'p', 'q'],
};

/** A product's name: "q p q⁻¹" under Hamilton's product, "q⁻¹ ⊗ p ⊗ q" under JPL's. */
export function productName(id: Exclude<RowId, 'p'>, jpl: boolean): string {
  return jpl ? jplProduct(...FACTORS[id]) : FACTORS[id].join(' ');
}
