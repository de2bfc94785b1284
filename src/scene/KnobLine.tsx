import { useEffect, useMemo } from 'react';
import { BufferGeometry, Float32BufferAttribute } from 'three';
import type { Derived, Vec3 } from '../quaternion';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';

interface KnobLineProps {
  readonly pick: (derived: Derived) => Vec3;
  readonly length: number;
  readonly color: string;
}

/** A thin line from the origin to an axis knob, so that a knob never floats on its own. */
export function KnobLine({ pick, length, color }: KnobLineProps) {
  const shade = useSceneColor(color);
  const geometry = useMemo(() => {
    const g = new BufferGeometry();
    g.setAttribute('position', new Float32BufferAttribute([0, 0, 0, 0, 0, length], 3));
    return g;
  }, [length]);
  useEffect(() => () => geometry.dispose(), [geometry]);
  useSceneUpdate((derived) => {
    const a = pick(derived);
    const positions = geometry.getAttribute('position');
    positions.setXYZ(1, a.x * length, a.y * length, a.z * length);
    positions.needsUpdate = true;
    geometry.computeBoundingSphere();
  });
  return (
    <lineSegments geometry={geometry}>
      {/* The coordinate axes' material: no shader program of its own. */}
      <lineBasicMaterial color={shade} transparent opacity={0.7} />
    </lineSegments>
  );
}
