import type { Derived } from '../../quaternion';
import { useSceneUpdate } from '../../scene/useSceneUpdate';
import type { AppState } from '../../state/store';
import { type AlgebraState, algebraState } from './state';

/** useSceneUpdate for this chapter, with the chapter's own choices passed apart. */
export function useAlgebraUpdate(
  update: (derived: Derived, state: AppState, algebra: AlgebraState) => void,
): void {
  useSceneUpdate((derived, state) => update(derived, state, algebraState.of(state)));
}
