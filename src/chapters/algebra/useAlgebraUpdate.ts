import type { Derived } from '../../quaternion';
import { useSceneUpdate } from '../../scene/useSceneUpdate';
import type { AppState } from '../../state/store';
import type { AlgebraState } from './algebraState';

/** useSceneUpdate for this chapter, with the chapter's own choices passed apart. */
export function useAlgebraUpdate(
  update: (derived: Derived, state: AppState, algebra: AlgebraState) => void,
): void {
  useSceneUpdate((derived, state) => update(derived, state, state.algebra));
}
