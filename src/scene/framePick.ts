import { type Derived, IDENTITY, type Quat } from '../quaternion';
import type { AppState } from '../state/store';

/** The rotation of the frame the user chose (world, q-frame or p-frame). */
export function chosenFrame(d: Derived, s: AppState): Quat {
  if (s.frame === 'q') return d.qFrame.rotation;
  if (s.frame === 'p') return d.pFrame.rotation;
  return IDENTITY;
}
