import { useThree } from '@react-three/fiber';
import { useLayoutEffect, useRef } from 'react';
import type { Derived } from '../../quaternion';
import { selectDerived } from '../../state/derived';
import { type AppState, useStore } from '../../state/store';
import { type AlgebraState, useAlgebra } from './algebraState';

/**
 * useSceneUpdate for this chapter: runs `update` at mount and on every change of the main
 * store or of the chapter's own store, and asks for a frame when only the latter changed
 * (the canvas redraws by itself on main-store changes).
 */
export function useAlgebraUpdate(
  update: (derived: Derived, state: AppState, algebra: AlgebraState) => void,
): void {
  const latest = useRef(update);
  latest.current = update;
  const invalidate = useThree((s) => s.invalidate);
  useLayoutEffect(() => {
    const run = () => {
      const state = useStore.getState();
      latest.current(selectDerived(state), state, useAlgebra.getState());
    };
    run();
    const offMain = useStore.subscribe(run);
    const offAlgebra = useAlgebra.subscribe(() => {
      run();
      invalidate();
    });
    return () => {
      offMain();
      offAlgebra();
    };
  }, [invalidate]);
}
