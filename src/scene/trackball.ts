/** The turn a trackball drag makes (scene/DragToTurn.tsx), from the core. */
import { mul, type Quat, rotationBetween, type Vec3 } from '../quaternion';

/**
 * The orientation `start` turned by the shortest turn that carries the trackball point `from`
 * to `to` (both relative to its centre): the drag's turn applied after the one it began with.
 */
export function trackballTurn(start: Quat, from: Vec3, to: Vec3): Quat {
  return mul(rotationBetween(from, to), start);
}
