/**
 * When a page drew its first frame, as the load steps read it. The app (and the empty canvas)
 * set <html data-ready="true"> right after the first WebGL frame; an init script stamps
 * performance.now() the moment that attribute flips. performance.now() counts from the
 * navigation's time origin, so the stamp is the time from navigation start.
 */
import type { Page } from '@playwright/test';
import { CannotMeasure } from './browser';

interface Stamps {
  __benchReadyAt?: number;
  /** Whether a service worker controlled the page when its first script ran. */
  __benchControlledAtStart?: boolean;
}

/** Runs in the page before its own scripts (serialised by addInitScript). */
export function stampReady(): void {
  const stamps = window as unknown as Stamps;
  stamps.__benchControlledAtStart = navigator.serviceWorker?.controller != null;
  const observer = new MutationObserver(() => {
    if (document.documentElement?.dataset.ready !== 'true') return;
    stamps.__benchReadyAt = performance.now();
    observer.disconnect();
  });
  // Init scripts run before <html> exists, so the document is watched (subtree) instead.
  observer.observe(document, { attributes: true, attributeFilter: ['data-ready'], subtree: true });
}

export interface Ready {
  /** Navigation start → data-ready="true", ms. */
  readonly readyMs: number;
  /** The same moment as wall-clock time (ms since 1970), to compare with request timings. */
  readonly readyEpochMs: number;
  readonly controlledAtStart: boolean;
}

/**
 * Reads the stamp of a page already known to be ready. A page that a service worker served
 * is not a first visit, so it is refused rather than measured.
 */
export async function readReady(page: Page): Promise<Ready> {
  const ready = await page.evaluate(() => {
    const stamps = window as unknown as Stamps;
    const readyMs = stamps.__benchReadyAt ?? Number.NaN;
    return {
      readyMs,
      readyEpochMs: performance.timeOrigin + readyMs,
      controlledAtStart: stamps.__benchControlledAtStart === true,
    };
  });
  if (!Number.isFinite(ready.readyMs)) throw new CannotMeasure('data-ready was never stamped');
  if (ready.controlledAtStart) {
    throw new CannotMeasure(`${page.url()}: a service worker served the load; not a first visit`);
  }
  return ready;
}
