import { firstFrameOr } from './components/firstFrame';

/** How long the worker waits for a first frame that never comes (a figure held offscreen). */
const REGISTER_WAIT_MS = 15_000;

/**
 * Registers the service worker of the build (see build/offline.ts), so the page works offline
 * once loaded. Relative URL: the worker's scope is the folder the site is served from.
 * When a new version takes over, `onUpdate` is told, so the page can offer a reload.
 */
export function registerOffline(onUpdate: () => void): void {
  if (!import.meta.env.PROD) return;
  const workers = serviceWorkers();
  if (!workers) return;
  // The first worker to take over a page loaded without one is not an update; any later one is
  // (on a first visit, the first worker claims the page, and a deploy after that is news).
  let controlled = workers.controller !== null;
  workers.addEventListener('controllerchange', () => {
    if (controlled) onUpdate();
    controlled = true;
  });
  // The worker's precache fetches and parses the whole site: it waits until the figure has been
  // drawn, so that it never competes with the first frame for the network or the processor.
  window.addEventListener('load', () => {
    firstFrameOr(REGISTER_WAIT_MS).then(() =>
      workers.register('./sw.js').catch(() => {
        // Offline use is a bonus: without it (private mode, file://) the page still works.
      }),
    );
  });
}

/**
 * The page's service worker container, or null where there is none. Reading it throws a
 * SecurityError in an opaque origin (an iframe with `sandbox="allow-scripts"`) and where the
 * browser blocks storage for the frame.
 */
function serviceWorkers(): ServiceWorkerContainer | null {
  try {
    return 'serviceWorker' in navigator ? navigator.serviceWorker : null;
  } catch {
    return null;
  }
}
