import { useEffect } from 'react';
import { setPlayheadHeld } from '../state/playhead';

/**
 * While `enabled` (an embed), holds time whenever the page is not on screen: a slide deck loads
 * the iframes of slides it has not shown yet, and a figure that plays on load must start when
 * its slide is shown, not seconds before. Inside an iframe the observer's implicit root is the
 * top-level viewport, so a slide off screen, or hidden with display: none, is not intersecting.
 * Held from the start, until the browser first says where the page is.
 */
export function useHoldOffscreen(enabled: boolean): void {
  useEffect(() => {
    if (!enabled || typeof IntersectionObserver === 'undefined') return;
    setPlayheadHeld(true);
    const observer = new IntersectionObserver((entries) => {
      const last = entries[entries.length - 1];
      if (last) setPlayheadHeld(!last.isIntersecting);
    });
    observer.observe(document.documentElement);
    return () => {
      observer.disconnect();
      setPlayheadHeld(false);
    };
  }, [enabled]);
}
