import { useRef } from 'react';
import type { Group } from 'three';
import type { Derived, Vec3 } from '../quaternion';
import type { AppState } from '../state/store';
import { MarkerDot } from './MarkerDot';
import { SceneLabel } from './SceneLabel';
import { CLIP_RADIUS } from './stereographicView';
import { useSceneUpdate } from './useSceneUpdate';

interface ProjectedPointProps {
  /** The point's projection, or null where it is at −1 (at infinity). */
  readonly pick: (derived: Derived, state: AppState) => Vec3 | null;
  readonly color: string;
  readonly label: string;
  readonly radius?: number;
}

/** A point of S³ as σ shows it: a small ball with its label, hidden at and near infinity. */
export function ProjectedPoint({ pick, color, label, radius = 0.06 }: ProjectedPointProps) {
  const at = useRef<Group>(null);
  useSceneUpdate((derived, state) => {
    const v = pick(derived, state);
    const group = at.current;
    if (!group) return;
    const shown = v !== null && Math.hypot(v.x, v.y, v.z) <= CLIP_RADIUS;
    group.visible = shown;
    if (shown) group.position.set(v.x, v.y, v.z);
  });
  return (
    <group ref={at}>
      <MarkerDot name={label} color={color} radius={radius} />
      <SceneLabel text={label} color={color} priority={3} />
    </group>
  );
}
