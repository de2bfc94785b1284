import { useRef } from 'react';
import type { Group } from 'three';
import type { Derived, Vec3 } from '../../quaternion';
import { SceneLabel } from '../../scene/SceneLabel';
import { useSceneColor } from '../../scene/useSceneColor';
import { useSceneUpdate } from '../../scene/useSceneUpdate';

interface TipMarkerProps {
  readonly pick: (derived: Derived) => Vec3;
  readonly color: string;
  readonly label: string;
  readonly visible?: boolean;
}

/**
 * A small wire ball around a point, labelled below it: marks where a second arrow ends when it
 * coincides with one already drawn (two identical arrows would fight for the same pixels).
 * Opaque lines, no translucent surface.
 */
export function TipMarker({ pick, color, label, visible = true }: TipMarkerProps) {
  const shade = useSceneColor(color);
  const at = useRef<Group>(null);
  useSceneUpdate((derived) => {
    const v = pick(derived);
    at.current?.position.set(v.x, v.y, v.z);
  });
  return (
    <group ref={at} visible={visible}>
      <mesh>
        <sphereGeometry args={[0.085, 10, 6]} />
        <meshBasicMaterial color={shade} wireframe />
      </mesh>
      <SceneLabel text={label} color={color} offset={[0.14, 0.1, -0.12]} />
    </group>
  );
}
