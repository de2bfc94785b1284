/**
 * The derived geometry of the current state, memoised on the four inputs it depends on, so
 * the scene (every frame) and the readouts (every render) share one computation per change.
 */
import { type Derived, derive } from '../quaternion';
import type { AppState } from './store';

let lastInput: Pick<AppState, 'n' | 'phi' | 'm' | 'theta'> | undefined;
let lastDerived: Derived | undefined;

/** derive() of the state's q and p; the same object while n, φ, m and θ are unchanged. */
export function selectDerived(state: Pick<AppState, 'n' | 'phi' | 'm' | 'theta'>): Derived {
  if (
    lastDerived &&
    lastInput &&
    lastInput.n === state.n &&
    lastInput.phi === state.phi &&
    lastInput.m === state.m &&
    lastInput.theta === state.theta
  ) {
    return lastDerived;
  }
  lastInput = { n: state.n, phi: state.phi, m: state.m, theta: state.theta };
  lastDerived = derive(lastInput);
  return lastDerived;
}
