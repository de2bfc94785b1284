import { useEffect, useState } from 'react';
import type { Derived } from '../../quaternion';
import { selectDerived } from '../../state/derived';
import { useStore } from '../../state/store';

/** While an angle plays, formulas are retypeset at most this often. */
const PLAYING_INTERVAL_MS = 250;

/**
 * The derived geometry for the formulas: every change at rest, but while an angle plays at most
 * every 250 ms. Typesetting one of these formulas costs KaTeX 1–2 ms; doing it for every
 * formula on every frame would eat the frame-rate budget of the scene.
 */
export function useCalmDerived(): Derived {
  const [derived, setDerived] = useState(() => selectDerived(useStore.getState()));
  useEffect(() => {
    let timer: ReturnType<typeof setTimeout> | undefined;
    let last = 0;
    const publish = () => {
      timer = undefined;
      last = performance.now();
      setDerived(selectDerived(useStore.getState()));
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
  return derived;
}
