import { type RefObject, useEffect, useState } from 'react';

/** What each watched element is told when it enters or leaves the viewport. */
const watchers = new Map<Element, (onScreen: boolean) => void>();
/** One observer for every watched element, made when the first one is watched. */
let observer: IntersectionObserver | null = null;

/**
 * Whether the element is in the viewport now. True until the browser has said otherwise (and
 * always where IntersectionObserver is missing), so that nothing waits for it to be seen.
 */
export function useOnScreen(target: RefObject<Element | null>): boolean {
  const [onScreen, setOnScreen] = useState(true);
  useEffect(() => {
    const element = target.current;
    if (!element || typeof IntersectionObserver === 'undefined') return;
    observer ??= new IntersectionObserver((entries) => {
      for (const entry of entries) watchers.get(entry.target)?.(entry.isIntersecting);
    });
    watchers.set(element, setOnScreen);
    observer.observe(element);
    return () => {
      observer?.unobserve(element);
      watchers.delete(element);
    };
  }, [target]);
  return onScreen;
}
