/**
 * Waiting for the page's first frame: <html data-ready="true">, set by the 3D scene after its
 * first visible frame, by a 2D chapter once painted, or by the no-WebGL figure. Work that can
 * wait (loading and running KaTeX, about 150 ms of the main thread and 75 KiB of the network)
 * waits for it, so that the figure is drawn first; after FIRST_FRAME_WAIT_MS it goes ahead
 * anyway. That is for a frame that never comes: on a slow phone the first frame may come
 * 2–3 s after the first formula is shown, and KaTeX must not take the network and the
 * processor from it then.
 */
export const FIRST_FRAME_WAIT_MS = 10_000;

let drawn: Promise<void> | null = null;

const isReady = () =>
  typeof document !== 'undefined' && document.documentElement.dataset.ready === 'true';

/** Resolves once the first frame has been drawn, or after FIRST_FRAME_WAIT_MS. */
export function firstFrame(): Promise<void> {
  drawn ??= firstFrameOr(FIRST_FRAME_WAIT_MS);
  return drawn;
}

/** Resolves once the first frame has been drawn, or after `maxWaitMs`, whichever comes first. */
export function firstFrameOr(maxWaitMs: number): Promise<void> {
  if (isReady()) return Promise.resolve();
  return new Promise((resolve) => {
    const root = document.documentElement;
    const done = () => {
      observer.disconnect();
      clearTimeout(timer);
      resolve();
    };
    const observer = new MutationObserver(() => {
      if (isReady()) done();
    });
    observer.observe(root, { attributes: true, attributeFilter: ['data-ready'] });
    const timer = setTimeout(done, maxWaitMs);
  });
}
