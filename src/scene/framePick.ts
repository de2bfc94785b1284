/**
 * The frame a scene is shown in, as one pure function of the state (DESIGN.md, Views: "a frame
 * means one thing everywhere"). A scene draws every object at R v, where v is its world
 * position and R the rotation returned here, inside a FrameGroup; the coordinate axes stay
 * outside it, so the labelled x, y, z are the frame's own axes. In the q-frame R n = +z (and m
 * lies in the yz-plane); in the p-frame R m = +z. Anything that needs the vectors as the scene
 * shows them (a computed camera, a test) turns them by this same R, e.g. `rotate(R, vec)`.
 */
import { type Derived, IDENTITY, type Quat } from '../quaternion';
import type { AppState } from '../state/store';

/** The rotation R of a scene's frame: objects at world position v are drawn at R v. */
export type FramePick = (derived: Derived, state: AppState) => Quat;

/**
 * The rotation of the frame the user chose: the identity for the world, `qFrame.rotation` for
 * the q-frame and `pFrame.rotation` for the p-frame (src/quaternion/frames.ts, specialFrame).
 * Every chapter with a frame choice uses it, except Special frames, which makes the turns one by
 * one (its model's framesRotation, equal to this after all three).
 */
export const chosenFrame: FramePick = (d, s) => {
  if (s.frame === 'q') return d.qFrame.rotation;
  if (s.frame === 'p') return d.pFrame.rotation;
  return IDENTITY;
};
