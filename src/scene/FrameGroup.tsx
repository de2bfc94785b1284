import { useFrame, useThree } from '@react-three/fiber';
import { type ReactNode, useRef } from 'react';
import { type Group, Quaternion } from 'three';
import type { Derived, Quat } from '../quaternion';
import type { AppState } from '../state/store';
import { useSceneUpdate } from './useSceneUpdate';

/** Angular speed of re-posing, radians per second: a half turn takes about 0.8 s. */
const TURN_SPEED = 4;

const target = new Quaternion();

interface FrameGroupProps {
  /** The rotation R of the frame to show: every child at world position v is drawn at R v. */
  readonly pick: (derived: Derived, state: AppState) => Quat;
  readonly children: ReactNode;
}

/**
 * Re-poses the whole scene in a frame (DESIGN.md geometry 5) by turning a group, never the
 * camera. The turn towards a new frame is animated along the shortest path (a slerp), so a step
 * of the special-frames chapter is seen as a turn about one coordinate axis.
 */
export function FrameGroup({ pick, children }: FrameGroupProps) {
  const group = useRef<Group>(null);
  const goal = useRef(new Quaternion());
  const first = useRef(true);
  const invalidate = useThree((s) => s.invalidate);

  useSceneUpdate((derived, state) => {
    const r = pick(derived, state);
    goal.current.set(r.x, r.y, r.z, r.w);
    if (first.current && group.current) {
      group.current.quaternion.copy(goal.current);
      first.current = false;
    }
    invalidate();
  });

  useFrame((_, delta) => {
    const g = group.current;
    if (!g) return;
    const angle = g.quaternion.angleTo(goal.current);
    if (angle < 1e-6) return;
    target.copy(goal.current);
    g.quaternion.rotateTowards(target, TURN_SPEED * Math.min(delta, 0.1));
    invalidate();
  });

  return <group ref={group}>{children}</group>;
}
