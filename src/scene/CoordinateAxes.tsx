import { useEffect, useMemo } from 'react';
import { BufferGeometry, Float32BufferAttribute } from 'three';
import { PALETTE } from './palette';
import { SceneLabel } from './SceneLabel';
import { useSceneColor } from './useSceneColor';

const EXTENT = 1.35;

/**
 * The x, y and z axes (i, j, k) as thin lines with labels at their positive ends (named
 * "axis x", "axis y", "axis z" in the scene, for the e2e tests).
 */
export function CoordinateAxes({ visible = true }: { readonly visible?: boolean }) {
  const geometry = useMemo(() => {
    const g = new BufferGeometry();
    g.setAttribute(
      'position',
      new Float32BufferAttribute(
        [-EXTENT, 0, 0, EXTENT, 0, 0, 0, -EXTENT, 0, 0, EXTENT, 0, 0, 0, -EXTENT, 0, 0, EXTENT],
        3,
      ),
    );
    return g;
  }, []);
  useEffect(() => () => geometry.dispose(), [geometry]);
  const axis = useSceneColor(PALETTE.axis);
  return (
    <group visible={visible}>
      <lineSegments geometry={geometry}>
        <lineBasicMaterial color={axis} transparent opacity={0.7} />
      </lineSegments>
      <group name="axis x" position={[EXTENT, 0, 0]}>
        <SceneLabel text="x (i)" color={PALETTE.axis} priority={0} />
      </group>
      <group name="axis y" position={[0, EXTENT, 0]}>
        <SceneLabel text="y (j)" color={PALETTE.axis} priority={0} />
      </group>
      <group name="axis z" position={[0, 0, EXTENT]}>
        <SceneLabel text="z (k)" color={PALETTE.axis} priority={0} />
      </group>
    </group>
  );
}
