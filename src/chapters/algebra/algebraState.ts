/**
 * The algebra chapter's own choices: which 3D picture is shown, the picked cell of the table,
 * how far the basis has turned, and the length of the quaternion whose inverse is shown.
 */
import { create } from 'zustand';
import type { BasisUnit } from '../../quaternion';

export type AlgebraView = 'product' | 'basis';

export interface AlgebraState {
  readonly view: AlgebraView;
  readonly row: BasisUnit;
  readonly column: BasisUnit;
  /** 0 shows i, j, k; 1 shows the article's i′, j′, k′. */
  readonly turn: number;
  /** a = s·q in the inverse block, so that |a| ≠ 1 can be seen. */
  readonly scale: number;
}

export const useAlgebra = create<AlgebraState>()(() => ({
  view: 'product',
  row: 'i',
  column: 'j',
  turn: 1,
  scale: 1.5,
}));

export function setAlgebra(patch: Partial<AlgebraState>): void {
  useAlgebra.setState(patch);
}
