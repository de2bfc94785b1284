/**
 * The algebra chapter's own choices (which 3D picture, the picked cell of the table, how far
 * the basis has turned, the length of the quaternion whose inverse is shown). They live in the
 * main store, so that a link, a preset, a reset and a lecture step carry them too.
 */
import { type AlgebraChoices, useStore } from '../../state/store';

export type { AlgebraView } from '../../state/store';
export { setAlgebra } from '../../state/store';
export type AlgebraState = AlgebraChoices;

/** Reads one value of the chapter's choices. */
export function useAlgebra<T>(select: (a: AlgebraChoices) => T): T {
  return useStore((s) => select(s.algebra));
}
