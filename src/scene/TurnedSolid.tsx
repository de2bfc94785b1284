import { useEffect, useMemo } from 'react';
import { BufferAttribute, BufferGeometry } from 'three';
import type { Derived, Quat, Vec3 } from '../quaternion';
import type { AppState } from '../state/store';
import { type SolidModel, turnSolid } from './solidModel';
import { useSceneUpdate } from './useSceneUpdate';

export interface SolidPose {
  /** The unit quaternion q that turns the model: each vertex v is drawn at vec(q v q⁻¹). */
  readonly rotation: Quat;
  /** Where the model's origin is drawn. */
  readonly at: Vec3;
}

interface TurnedSolidProps {
  readonly model: SolidModel;
  readonly pick: (derived: Derived, state: AppState) => SolidPose;
  readonly visible?: boolean;
  readonly opacity?: number;
}

/**
 * A solid (./solidModel.ts) turned by a quaternion of the live state. Its one geometry is made
 * once; on every change and every step of a playing angle the vertices are rewritten in place
 * by the core's rotation (no matrix of three.js turns it), so nothing is rebuilt per frame.
 */
export function TurnedSolid({ model, pick, visible = true, opacity = 1 }: TurnedSolidProps) {
  const geometry = useMemo(() => {
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(new Float32Array(model.positions), 3));
    g.setAttribute('normal', new BufferAttribute(new Float32Array(model.normals), 3));
    g.setAttribute('color', new BufferAttribute(model.colors, 3));
    return g;
  }, [model]);
  useEffect(() => () => geometry.dispose(), [geometry]);

  useSceneUpdate((derived, state) => {
    const { rotation, at } = pick(derived, state);
    const position = geometry.getAttribute('position') as BufferAttribute;
    const normal = geometry.getAttribute('normal') as BufferAttribute;
    turnSolid(model, rotation, at, position.array as Float32Array, normal.array as Float32Array);
    position.needsUpdate = true;
    normal.needsUpdate = true;
    geometry.computeBoundingSphere();
  });

  return (
    <mesh geometry={geometry} visible={visible}>
      <meshLambertMaterial
        vertexColors
        transparent={opacity < 1}
        opacity={opacity}
        depthWrite={opacity >= 1}
      />
    </mesh>
  );
}
