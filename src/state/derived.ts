/**
 * The derived geometry of the current state, memoised on the four inputs it depends on, so
 * the scene (every frame) and the readouts (every render) share one computation per change.
 */
import { type Derived, derive } from '../quaternion';
import type { AppState } from './store';

type Input = Pick<AppState, 'n' | 'phi' | 'm' | 'theta'>;

/**
 * The last few inputs and their results. While an angle plays, the scene follows the playhead
 * (./playhead.ts) in every frame, the DOM follows the live state at its calm rate (./live.ts),
 * and the store holds the value last committed: three states that differ, with an entry for
 * each, so that none evicts another's result.
 */
const CACHE_SIZE = 3;
const cache: { input: Input; derived: Derived }[] = [];

/** derive() of the state's q and p; the same object while n, φ, m and θ are unchanged. */
export function selectDerived(state: Input): Derived {
  for (const entry of cache) {
    const i = entry.input;
    if (i.n === state.n && i.phi === state.phi && i.m === state.m && i.theta === state.theta) {
      return entry.derived;
    }
  }
  const input = { n: state.n, phi: state.phi, m: state.m, theta: state.theta };
  const entry = { input, derived: derive(input) };
  cache.unshift(entry);
  cache.length = Math.min(cache.length, CACHE_SIZE);
  return entry.derived;
}
