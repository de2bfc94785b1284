import { useLayoutEffect, useRef } from 'react';
import type { Derived } from '../../quaternion';
import { selectDerived } from '../../state/derived';
import { type AppState, useStore } from '../../state/store';
import type { AlgebraState } from './algebraState';

/**
 * useSceneUpdate for this chapter: runs `update` at mount and on every change of the store,
 * with the chapter's own choices passed apart.
 */
export function useAlgebraUpdate(
  update: (derived: Derived, state: AppState, algebra: AlgebraState) => void,
): void {
  const latest = useRef(update);
  latest.current = update;
  useLayoutEffect(() => {
    const run = () => {
      const state = useStore.getState();
      latest.current(selectDerived(state), state, state.algebra);
    };
    run();
    // The canvas asks for a frame on every store change by itself.
    return useStore.subscribe(run);
  }, []);
}
