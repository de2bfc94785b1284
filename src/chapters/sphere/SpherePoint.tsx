import { useRef } from 'react';
import type { Group } from 'three';
import type { Derived, Vec3 } from '../../quaternion';
import { SceneLabel } from '../../scene/SceneLabel';
import { useSceneColor } from '../../scene/useSceneColor';
import { useSceneUpdate } from '../../scene/useSceneUpdate';
import { CLIP_RADIUS } from './model';

interface SpherePointProps {
  /** The point's projection, or null where it is at −1 (at infinity). */
  readonly pick: (derived: Derived) => Vec3 | null;
  readonly color: string;
  readonly label: string;
  readonly radius?: number;
}

/** A point of S³ as σ shows it: a small ball with its label, hidden at and near infinity. */
export function SpherePoint({ pick, color, label, radius = 0.06 }: SpherePointProps) {
  const shade = useSceneColor(color);
  const at = useRef<Group>(null);
  useSceneUpdate((derived) => {
    const v = pick(derived);
    const group = at.current;
    if (!group) return;
    const shown = v !== null && Math.hypot(v.x, v.y, v.z) <= CLIP_RADIUS;
    group.visible = shown;
    if (shown) group.position.set(v.x, v.y, v.z);
  });
  return (
    <group ref={at}>
      <mesh>
        <sphereGeometry args={[radius, 14, 10]} />
        <meshBasicMaterial color={shade} />
      </mesh>
      <SceneLabel text={label} color={color} offset={[0.1, 0.08, 0.1]} priority={3} />
    </group>
  );
}
