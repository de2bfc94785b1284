import { useEffect, useMemo } from 'react';
import { BackSide, BufferAttribute, BufferGeometry, FrontSide } from 'three';
import type { Derived } from '../quaternion';
import type { AppState } from '../state/store';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';

interface StripMeshProps {
  /** Most cross-sections the strip can have; its buffers are allocated once for this many. */
  readonly capacity: number;
  /**
   * Writes the strip's cross-sections: for section k, its two edge points at 6k…6k+5 of
   * `positions` and the surface normal there (twice) at the same places of `normals`. Returns
   * how many sections it wrote.
   */
  readonly fill: (
    positions: Float32Array,
    normals: Float32Array,
    derived: Derived,
    state: AppState,
  ) => number;
  /** The colour of the side the normals point out of, and of the other side. */
  readonly front: string;
  readonly back: string;
  readonly visible?: boolean;
}

/**
 * A ribbon (a belt) through a row of cross-sections, its two sides in two colours so that a
 * twist can be seen. One geometry, allocated once; its positions and normals are rewritten in
 * place on every change and every step of a playing angle.
 */
export function StripMesh({ capacity, fill, front, back, visible = true }: StripMeshProps) {
  const frontShade = useSceneColor(front);
  const backShade = useSceneColor(back);
  const geometry = useMemo(() => {
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(new Float32Array(6 * capacity), 3));
    g.setAttribute('normal', new BufferAttribute(new Float32Array(6 * capacity), 3));
    const index: number[] = [];
    for (let k = 0; k + 1 < capacity; k++) {
      const [a, b, c, d] = [2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3];
      index.push(a, c, b, b, c, d);
    }
    g.setIndex(index);
    g.setDrawRange(0, 0);
    return g;
  }, [capacity]);
  useEffect(() => () => geometry.dispose(), [geometry]);

  useSceneUpdate((derived, state) => {
    const position = geometry.getAttribute('position') as BufferAttribute;
    const normal = geometry.getAttribute('normal') as BufferAttribute;
    const sections = Math.min(
      capacity,
      fill(position.array as Float32Array, normal.array as Float32Array, derived, state),
    );
    position.needsUpdate = true;
    normal.needsUpdate = true;
    geometry.setDrawRange(0, Math.max(0, sections - 1) * 6);
    geometry.computeBoundingSphere();
  });

  return (
    <group visible={visible}>
      <mesh geometry={geometry}>
        <meshLambertMaterial color={frontShade} side={FrontSide} />
      </mesh>
      <mesh geometry={geometry}>
        <meshLambertMaterial color={backShade} side={BackSide} />
      </mesh>
    </group>
  );
}
