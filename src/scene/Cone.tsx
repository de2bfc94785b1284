import { useRef } from 'react';
import { DoubleSide, type Group, type Mesh, Quaternion, Vector3 } from 'three';
import type { ConeShape, Derived } from '../quaternion';
import type { AppState } from '../state/store';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';

const UP = new Vector3(0, 1, 0);
const direction = new Vector3();
const orientation = new Quaternion();
/** Below this, a dimension is drawn as this much instead, so the matrix stays invertible. */
const THIN = 1e-4;

interface ConeProps {
  readonly pick: (derived: Derived, state: AppState) => ConeShape;
  readonly color: string;
  readonly visible?: boolean;
}

/**
 * The translucent cone swept by an arrow turning about an axis: apex at the origin, base the
 * circle its tip runs on. A zero radius leaves only the axis; a zero height gives a flat disc.
 */
export function Cone({ pick, color, visible = true }: ConeProps) {
  const shade = useSceneColor(color);
  const frame = useRef<Group>(null);
  const mesh = useRef<Mesh>(null);
  useSceneUpdate((derived, state) => {
    if (!frame.current || !mesh.current) return;
    const { axis, radius, height } = pick(derived, state);
    direction.set(axis.x, axis.y, axis.z);
    frame.current.quaternion.copy(orientation.setFromUnitVectors(UP, direction));
    mesh.current.visible = radius > THIN;
    const h = Math.abs(height) > THIN ? height : THIN;
    // three's cone has its apex at +1/2 on y: flip it so the apex sits at the origin.
    mesh.current.scale.set(Math.max(radius, THIN), -h, Math.max(radius, THIN));
    mesh.current.position.set(0, h / 2, 0);
  });
  return (
    <group ref={frame} visible={visible}>
      <mesh ref={mesh} renderOrder={-1}>
        <coneGeometry args={[1, 1, 64, 1, true]} />
        <meshBasicMaterial
          color={shade}
          transparent
          opacity={0.12}
          depthWrite={false}
          side={DoubleSide}
          // One colour with no depth writes looks the same whichever face is drawn first, so one
          // double-sided pass will do: three's default is a back pass and a front pass, with a
          // shader program for each, both compiled before the first frame.
          forceSinglePass
        />
      </mesh>
    </group>
  );
}
