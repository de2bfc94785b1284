import { useRef } from 'react';
import type { Group } from 'three';
import type { Vec3 } from '../../quaternion';
import { SceneLabel } from '../../scene/SceneLabel';
import { useSceneColor } from '../../scene/useSceneColor';
import type { AlgebraState } from './state';
import { useAlgebraUpdate } from './useAlgebraUpdate';

interface TipMarkerProps {
  readonly pick: (algebra: AlgebraState) => Vec3;
  readonly color: string;
  readonly label: string;
}

/** A ring-like marker and a label at a point: the computed product, laid over the arrow it should equal. */
export function TipMarker({ pick, color, label }: TipMarkerProps) {
  const shade = useSceneColor(color);
  const at = useRef<Group>(null);
  useAlgebraUpdate((_d, _s, algebra) => {
    const p = pick(algebra);
    at.current?.position.set(p.x, p.y, p.z);
  });
  return (
    <group ref={at}>
      <mesh>
        <sphereGeometry args={[0.055, 16, 12]} />
        <meshLambertMaterial color={shade} transparent opacity={0.75} />
      </mesh>
      <SceneLabel color={color} text={label} offset={[0, 0, -0.14]} />
    </group>
  );
}
