import { useEffect, useState } from 'react';
import { type AppState, useStore } from '../../state/store';

/** While an angle plays, a calm value is refreshed at most this often. */
const PLAYING_INTERVAL_MS = 250;

/**
 * The store's state for the formulas: fresh on every change at rest, but at most every 250 ms
 * while an angle plays. KaTeX takes a millisecond or two per formula; retypesetting every
 * formula on every frame would eat the frame budget of the scene. (The planes chapter uses it
 * too; it would sit well in src/components.)
 */
export function useCalmState(): AppState {
  const [state, setState] = useState(() => useStore.getState());
  useEffect(() => {
    let timer: ReturnType<typeof setTimeout> | undefined;
    let last = 0;
    const publish = () => {
      timer = undefined;
      last = performance.now();
      setState(useStore.getState());
    };
    publish();
    const unsubscribe = useStore.subscribe((s) => {
      if (!(s.playing.phi || s.playing.theta)) {
        clearTimeout(timer);
        publish();
      } else if (timer === undefined) {
        timer = setTimeout(publish, Math.max(0, PLAYING_INTERVAL_MS - (performance.now() - last)));
      }
    });
    return () => {
      unsubscribe();
      clearTimeout(timer);
    };
  }, []);
  return state;
}
