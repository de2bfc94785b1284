import { useEffect, useMemo, useRef } from 'react';
import {
  BufferGeometry,
  DoubleSide,
  Float32BufferAttribute,
  type Group,
  type LineLoop,
  Quaternion,
  Vector3,
} from 'three';
import type { CylinderShape, Derived } from '../quaternion';
import type { AppState } from '../state/store';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';

/** Radii below this draw no surface: the cylinder has become its axis line. */
const MIN_RADIUS = 1e-4;
const RING_SEGMENTS = 96;

const UP = new Vector3(0, 1, 0);
const direction = new Vector3();
const orientation = new Quaternion();

/** A unit circle in the xz-plane (y = 0), the cross-section of three's cylinder; disposed on unmount. */
function useUnitCircle(): BufferGeometry {
  const circle = useMemo(() => {
    const positions: number[] = [];
    for (let i = 0; i < RING_SEGMENTS; i++) {
      const a = (2 * Math.PI * i) / RING_SEGMENTS;
      positions.push(Math.cos(a), 0, Math.sin(a));
    }
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    return geometry;
  }, []);
  useEffect(() => () => circle.dispose(), [circle]);
  return circle;
}

interface CylinderProps {
  readonly pick: (derived: Derived, state: AppState) => CylinderShape;
  /** Height along the axis at which to draw a bright ring (where the moving tip is). */
  readonly ringAt?: (derived: Derived, state: AppState) => number;
  readonly color: string;
  readonly visible?: boolean;
}

/**
 * A translucent cylinder about an axis through the origin, with rims and an optional ring at
 * the moving tip. Drawn in one pass with depthWrite off, so it never hides what is inside it.
 */
export function Cylinder({ pick, ringAt, color, visible = true }: CylinderProps) {
  const shade = useSceneColor(color);
  const frame = useRef<Group>(null);
  const surface = useRef<Group>(null);
  const ring = useRef<LineLoop>(null);
  const circle = useUnitCircle();

  useSceneUpdate((derived, state) => {
    if (!frame.current || !surface.current) return;
    const { axis, radius, halfHeight } = pick(derived, state);
    direction.set(axis.x, axis.y, axis.z);
    frame.current.quaternion.copy(orientation.setFromUnitVectors(UP, direction));
    const hasSurface = radius > MIN_RADIUS;
    surface.current.visible = hasSurface;
    surface.current.scale.set(radius, halfHeight, radius);
    if (ring.current) {
      ring.current.visible = hasSurface && ringAt !== undefined;
      const h = ringAt ? ringAt(derived, state) : 0;
      ring.current.scale.set(radius, 1, radius);
      ring.current.position.set(0, h, 0);
    }
  });

  return (
    <group ref={frame} visible={visible}>
      <group ref={surface}>
        <mesh renderOrder={-1}>
          <cylinderGeometry args={[1, 1, 2, 64, 1, true]} />
          <meshBasicMaterial
            color={shade}
            transparent
            opacity={0.13}
            depthWrite={false}
            side={DoubleSide}
            // One colour with no depth writes looks the same whichever face is drawn first, so one
            // double-sided pass will do: three's default is a back pass and a front pass, with a
            // shader program for each, both compiled before the first frame.
            forceSinglePass
          />
        </mesh>
        <lineLoop geometry={circle} position={[0, 1, 0]}>
          <lineBasicMaterial color={shade} transparent opacity={0.55} />
        </lineLoop>
        <lineLoop geometry={circle} position={[0, -1, 0]}>
          <lineBasicMaterial color={shade} transparent opacity={0.55} />
        </lineLoop>
      </group>
      <lineLoop ref={ring} geometry={circle}>
        <lineBasicMaterial color={shade} transparent opacity={0.9} />
      </lineLoop>
    </group>
  );
}
