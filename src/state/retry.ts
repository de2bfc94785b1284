/**
 * Loading a lazily loaded part of the page (a chunk: KaTeX, the 3D scene, a chapter) until it
 * comes. A failed import is not final: the network may be back a moment later, and the browser
 * fetches a chunk again when it is imported again. While a part waits to be tried again the
 * page status counts it, and the page says "part of the page could not be loaded; retrying".
 */
import { usePageStatus } from './status';

/** The first wait after a failure, ms; each further failure doubles it, up to RETRY_MAX_MS. */
export const RETRY_FIRST_MS = 1000;
export const RETRY_MAX_MS = 30_000;
/**
 * After this many failures in a row the page offers a reload as well. Some browsers keep a
 * dynamic import that failed as failed, so importing it again never fetches it again; a reload
 * does, and the link keeps the view.
 */
export const RELOAD_OFFERED_AFTER = 3;

export interface Retrying<T> {
  /** The first load that succeeds. It never rejects. */
  readonly loaded: Promise<T>;
  /** Gives up (the part is no longer wanted): no more tries, and `loaded` never settles. */
  stop(): void;
}

const toError = (error: unknown) => (error instanceof Error ? error : new Error(String(error)));

const countFailing = (by: 1 | -1) =>
  usePageStatus.setState((s) => ({ retrying: Math.max(0, s.retrying + by) }));
const countStuck = (by: 1 | -1) =>
  usePageStatus.setState((s) => ({ stuck: Math.max(0, s.stuck + by) }));

/**
 * Calls `load` until it succeeds. After a failure it waits RETRY_FIRST_MS, then twice as long
 * each time (at most RETRY_MAX_MS), or until `online` fires on `events` (the window), whichever
 * comes first. `onFailure` hears every failure.
 */
export function loadRetrying<T>(
  load: () => Promise<T>,
  onFailure?: (error: Error) => void,
  events: EventTarget | undefined = globalThis.window,
): Retrying<T> {
  let stopped = false;
  let failing = false;
  let failures = 0;
  let cancelWait = () => {};
  const setFailing = (on: boolean) => {
    if (!on) {
      if (failures >= RELOAD_OFFERED_AFTER) countStuck(-1);
      failures = 0;
    } else if (++failures === RELOAD_OFFERED_AFTER) countStuck(1);
    if (on === failing) return;
    failing = on;
    countFailing(on ? 1 : -1);
  };
  const loaded = new Promise<T>((resolve) => {
    const attempt = (wait: number) => {
      load().then(
        (value) => {
          if (stopped) return;
          setFailing(false);
          resolve(value);
        },
        (error: unknown) => {
          if (stopped) return;
          setFailing(true);
          onFailure?.(toError(error));
          const again = () => {
            cancelWait();
            attempt(Math.min(2 * wait, RETRY_MAX_MS));
          };
          const timer = setTimeout(again, wait);
          events?.addEventListener('online', again);
          cancelWait = () => {
            clearTimeout(timer);
            events?.removeEventListener('online', again);
          };
        },
      );
    };
    attempt(RETRY_FIRST_MS);
  });
  return {
    loaded,
    stop() {
      stopped = true;
      cancelWait();
      setFailing(false);
    },
  };
}
