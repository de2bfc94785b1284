import { useFrame, useThree } from '@react-three/fiber';
import { type ReactNode, useRef } from 'react';
import { type Group, Quaternion } from 'three';
import { prefersReducedMotion } from '../state/motion';
import type { AppState } from '../state/store';
import { CoordinateAxes } from './CoordinateAxes';
import type { FramePick } from './framePick';
import { useSceneUpdate } from './useSceneUpdate';

/** How long the turn into a newly chosen frame takes, in seconds. */
export const FRAME_TURN_SECONDS = 1;
/** The longest step of time one drawn frame may advance the turn (a background tab, a stall). */
const MAX_STEP_SECONDS = 0.1;

/**
 * How far the turn has got (0 to 1) when its time has run the fraction t (0 to 1): eased in and
 * out (cubic), so the turn starts and ends at rest, and half-way at t = 1/2.
 */
export function easeTurn(t: number): number {
  return t < 0.5 ? 4 * t * t * t : 1 - (-2 * t + 2) ** 3 / 2;
}

const byFrame = (s: AppState): unknown => s.frame;

interface FrameGroupProps {
  /** The rotation R of the frame to show: every child at world position v is drawn at R v. */
  readonly pick: FramePick;
  /**
   * What the user chose that `pick` depends on (the frame, by default). When it changes, the
   * scene turns into the new frame over FRAME_TURN_SECONDS; any other change of R (an axis
   * dragged in the q-frame) is followed at once.
   */
  readonly choice?: (state: AppState) => unknown;
  /**
   * Whether the coordinate axes are shown (not drawn here when absent: the scene draws them
   * itself, outside this group). Drawn still, outside the turning group, they are the frame's axes.
   */
  readonly axes?: boolean;
  /** Other things in the frame's own coordinates that do not turn (a sphere's grid). */
  readonly still?: ReactNode;
  readonly children: ReactNode;
}

/**
 * Shows the scene in a frame (DESIGN.md geometry 5 and Views) by turning a group, never the
 * camera: the objects are drawn in the frame's coordinates, while the axes (and `still`) stay
 * where they are and so are labelled as the frame's x, y and z. A new choice of frame is turned
 * to along the shortest path (a slerp, eased; a jump with prefers-reduced-motion), so a step of
 * the special-frames chapter is seen as a turn about one coordinate axis. The turn is made in
 * place in the render loop; the store is not written while it runs.
 */
export function FrameGroup({ pick, choice = byFrame, axes, still, children }: FrameGroupProps) {
  const group = useRef<Group>(null);
  const goal = useRef(new Quaternion());
  const from = useRef(new Quaternion());
  /** How far the turn has got, 0 to 1; 1 when at rest in the goal. */
  const progress = useRef(1);
  const chosen = useRef<{ value: unknown } | null>(null);
  const invalidate = useThree((s) => s.invalidate);

  useSceneUpdate((derived, state) => {
    const g = group.current;
    if (!g) return;
    const r = pick(derived, state);
    goal.current.set(r.x, r.y, r.z, r.w);
    const value = choice(state);
    if (chosen.current !== null && chosen.current.value !== value && !prefersReducedMotion()) {
      from.current.copy(g.quaternion);
      progress.current = 0;
    }
    chosen.current = { value };
    if (progress.current >= 1) g.quaternion.copy(goal.current);
    invalidate();
  });

  useFrame((_, delta) => {
    const g = group.current;
    if (!g || progress.current >= 1) return;
    progress.current = Math.min(
      1,
      progress.current + Math.min(delta, MAX_STEP_SECONDS) / FRAME_TURN_SECONDS,
    );
    // The goal is read live, so an axis dragged during the turn is where the turn ends.
    g.quaternion.slerpQuaternions(from.current, goal.current, easeTurn(progress.current));
    invalidate();
  });

  return (
    <>
      {axes !== undefined && <CoordinateAxes visible={axes} />}
      {still}
      <group ref={group}>{children}</group>
    </>
  );
}
