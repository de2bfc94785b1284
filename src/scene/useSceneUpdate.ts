import { useThree } from '@react-three/fiber';
import { useLayoutEffect, useRef } from 'react';
import type { Derived } from '../quaternion';
import { selectDerived } from '../state/derived';
import { subscribePlayhead, withPlayhead } from '../state/playhead';
import { type AppState, useStore } from '../state/store';

/**
 * Calls `update` with the live state (the store's, with the playing angles where the playhead
 * has them) at mount, synchronously on every store change, and on every step of the playhead:
 * before the frame that shows the change is drawn, so the input-to-frame latency is at most one
 * frame. Scenes mutate three objects in place here: a slider drag or a playing angle causes no
 * React render of the scene (R3F pitfalls: never setState per frame).
 */
export function useSceneUpdate(update: (derived: Derived, state: AppState) => void): void {
  const latest = useRef(update);
  latest.current = update;
  const invalidate = useThree((s) => s.invalidate);
  useLayoutEffect(() => {
    const run = () => {
      const state = withPlayhead(useStore.getState());
      latest.current(selectDerived(state), state);
    };
    run();
    // The canvas draws on demand: an object that appears (a chapter switch) asks for a frame.
    invalidate();
    const stopStore = useStore.subscribe(run);
    const stopPlayhead = subscribePlayhead(run);
    return () => {
      stopStore();
      stopPlayhead();
    };
  }, [invalidate]);
}
