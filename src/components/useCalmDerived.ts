import { type RefObject, useEffect, useState } from 'react';
import type { Derived } from '../quaternion';
import { selectDerived } from '../state/derived';
import { type AppState, useStore } from '../state/store';

/** While an angle plays, formulas are retypeset at most this often. */
const PLAYING_INTERVAL_MS = 500;

const isPlaying = (s: AppState) => s.playing.phi || s.playing.theta;

/**
 * The derived geometry for the live formulas. At rest it follows every change. While an angle
 * plays it follows at most every 500 ms, and only while `target` is on screen: typesetting one
 * of these formulas costs KaTeX 1–2 ms plus a relayout of its DOM, and doing that for every
 * formula on every frame would eat the scene's frame-rate budget. The formulas catch up as soon
 * as they scroll into view or the angles stop.
 */
export function useCalmDerived(target: RefObject<Element | null>): Derived {
  const [derived, setDerived] = useState(() => selectDerived(useStore.getState()));
  useEffect(() => {
    let timer: ReturnType<typeof setTimeout> | undefined;
    let last = 0;
    let onScreen = true;
    const publish = () => {
      clearTimeout(timer);
      timer = undefined;
      last = performance.now();
      setDerived(selectDerived(useStore.getState()));
    };
    const observer =
      typeof IntersectionObserver === 'undefined'
        ? undefined
        : new IntersectionObserver((entries) => {
            onScreen = entries.some((e) => e.isIntersecting);
            if (onScreen) publish();
          });
    if (observer && target.current) observer.observe(target.current);
    publish();
    const unsubscribe = useStore.subscribe((s) => {
      if (!isPlaying(s)) publish();
      else if (onScreen && timer === undefined)
        timer = setTimeout(publish, Math.max(0, PLAYING_INTERVAL_MS - (performance.now() - last)));
    });
    return () => {
      unsubscribe();
      observer?.disconnect();
      clearTimeout(timer);
    };
  }, [target]);
  return derived;
}
