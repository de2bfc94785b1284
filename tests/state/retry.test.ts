import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import {
  loadRetrying,
  RELOAD_OFFERED_AFTER,
  RETRY_FIRST_MS,
  RETRY_MAX_MS,
} from '../../src/state/retry';
import { usePageStatus } from '../../src/state/status';

/** A load that fails `failures` times, then gives `value`. */
function flaky<T>(failures: number, value: T) {
  let calls = 0;
  const load = vi.fn(() =>
    ++calls <= failures ? Promise.reject(new Error('offline')) : Promise.resolve(value),
  );
  return load;
}

describe('loadRetrying', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    usePageStatus.setState({ retrying: 0, stuck: 0 });
  });
  afterEach(() => vi.useRealTimers());

  it('tries again after a wait that doubles, and resolves with the first success', async () => {
    const load = flaky(3, 'katex');
    const failures: string[] = [];
    const { loaded } = loadRetrying(load, (e) => failures.push(e.message), new EventTarget());
    await vi.advanceTimersByTimeAsync(0);
    expect(load).toHaveBeenCalledTimes(1);
    await vi.advanceTimersByTimeAsync(RETRY_FIRST_MS);
    expect(load).toHaveBeenCalledTimes(2);
    await vi.advanceTimersByTimeAsync(2 * RETRY_FIRST_MS - 1);
    expect(load).toHaveBeenCalledTimes(2);
    await vi.advanceTimersByTimeAsync(1);
    expect(load).toHaveBeenCalledTimes(3);
    await vi.advanceTimersByTimeAsync(4 * RETRY_FIRST_MS);
    await expect(loaded).resolves.toBe('katex');
    expect(failures).toEqual(['offline', 'offline', 'offline']);
  });

  it('never waits longer than RETRY_MAX_MS', async () => {
    const load = flaky(Number.POSITIVE_INFINITY, 1);
    loadRetrying(load, undefined, new EventTarget());
    await vi.advanceTimersByTimeAsync(RETRY_FIRST_MS * 2 ** 10);
    const calls = load.mock.calls.length;
    await vi.advanceTimersByTimeAsync(RETRY_MAX_MS);
    expect(load).toHaveBeenCalledTimes(calls + 1);
  });

  it('tries again at once when the browser is back online', async () => {
    const events = new EventTarget();
    const load = flaky(1, 'scene');
    const { loaded } = loadRetrying(load, undefined, events);
    await vi.advanceTimersByTimeAsync(0);
    events.dispatchEvent(new Event('online'));
    await expect(loaded).resolves.toBe('scene');
    expect(load).toHaveBeenCalledTimes(2);
    // The timer of that wait is gone: nothing is tried again later.
    await vi.advanceTimersByTimeAsync(RETRY_MAX_MS);
    expect(load).toHaveBeenCalledTimes(2);
  });

  it('counts the part in the page status while it waits, and not once it has loaded', async () => {
    const { loaded } = loadRetrying(flaky(1, 0), undefined, new EventTarget());
    await vi.advanceTimersByTimeAsync(0);
    expect(usePageStatus.getState().retrying).toBe(1);
    await vi.advanceTimersByTimeAsync(RETRY_FIRST_MS);
    await loaded;
    expect(usePageStatus.getState().retrying).toBe(0);
  });

  it('stops trying, and stops counting, when it is no longer wanted', async () => {
    const load = flaky(5, 0);
    const retrying = loadRetrying(load, undefined, new EventTarget());
    await vi.advanceTimersByTimeAsync(0);
    retrying.stop();
    expect(usePageStatus.getState().retrying).toBe(0);
    await vi.advanceTimersByTimeAsync(RETRY_MAX_MS);
    expect(load).toHaveBeenCalledTimes(1);
  });

  it('offers a reload once a part has failed RELOAD_OFFERED_AFTER times in a row', async () => {
    // Some browsers keep a failed dynamic import failed: importing it again never fetches it.
    const load = flaky(Number.POSITIVE_INFINITY, 0);
    const retrying = loadRetrying(load, undefined, new EventTarget());
    let wait = RETRY_FIRST_MS;
    await vi.advanceTimersByTimeAsync(0);
    for (let failed = 1; failed < RELOAD_OFFERED_AFTER; failed++) {
      expect(usePageStatus.getState().stuck).toBe(0);
      await vi.advanceTimersByTimeAsync(wait);
      wait *= 2;
    }
    expect(load).toHaveBeenCalledTimes(RELOAD_OFFERED_AFTER);
    expect(usePageStatus.getState().stuck).toBe(1);
    // Counted once, however long it goes on failing.
    await vi.advanceTimersByTimeAsync(RETRY_MAX_MS * 3);
    expect(usePageStatus.getState().stuck).toBe(1);
    retrying.stop();
    expect(usePageStatus.getState()).toMatchObject({ stuck: 0, retrying: 0 });
  });

  it('withdraws the offer when the part loads after all', async () => {
    const { loaded } = loadRetrying(
      flaky(RELOAD_OFFERED_AFTER, 'late'),
      undefined,
      new EventTarget(),
    );
    await vi.advanceTimersByTimeAsync(RETRY_FIRST_MS * 2 ** RELOAD_OFFERED_AFTER);
    await expect(loaded).resolves.toBe('late');
    expect(usePageStatus.getState()).toMatchObject({ stuck: 0, retrying: 0 });
  });
});
