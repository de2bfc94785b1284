import type { ThreeEvent } from '@react-three/fiber';
import { useRef, useState } from 'react';
import { type Group, type Mesh, Sphere, Vector3 } from 'three';
import type { Derived, Vec3 } from '../quaternion';
import { setAxis } from '../state/store';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';
import { setOrbitEnabled } from './view';

/** The handle sits on the axis at this distance from the origin; dragging keeps it on that sphere. */
const RADIUS = 1.2;
const sphere = new Sphere(new Vector3(), RADIUS);
const hit = new Vector3();

interface AxisHandleProps {
  readonly which: 'n' | 'm';
  readonly pick: (derived: Derived) => Vec3;
  readonly color: string;
  readonly label: string;
}

/**
 * A knob at the tip of an axis that can be dragged over a sphere to turn the axis. The sliders
 * and the typed axis do the same from the keyboard; this is the direct-manipulation path.
 */
export function AxisHandle({ which, pick, color, label }: AxisHandleProps) {
  const shade = useSceneColor(color);
  const knob = useRef<Mesh>(null);
  const dragging = useRef(false);
  const [hover, setHover] = useState(false);

  useSceneUpdate((derived) => {
    const a = pick(derived);
    knob.current?.position.set(a.x * RADIUS, a.y * RADIUS, a.z * RADIUS);
  });

  const move = (e: ThreeEvent<PointerEvent>) => {
    if (!dragging.current) return;
    e.stopPropagation();
    if (!e.ray.intersectSphere(sphere, hit)) return;
    // The scene may be shown turned into a frame: undo that turn to get the axis in world terms.
    const parent = knob.current?.parent as Group | null | undefined;
    if (parent) parent.worldToLocal(hit);
    setAxis(which, { x: hit.x, y: hit.y, z: hit.z });
  };

  return (
    <mesh
      ref={knob}
      name={label}
      onPointerDown={(e) => {
        e.stopPropagation();
        dragging.current = true;
        setOrbitEnabled(false);
        (e.target as Element).setPointerCapture?.(e.pointerId);
      }}
      onPointerMove={move}
      onPointerUp={(e) => {
        dragging.current = false;
        setOrbitEnabled(true);
        (e.target as Element).releasePointerCapture?.(e.pointerId);
      }}
      onPointerOver={() => setHover(true)}
      onPointerOut={() => setHover(false)}
    >
      <sphereGeometry args={[hover ? 0.07 : 0.055, 16, 12]} />
      <meshLambertMaterial color={shade} emissive={shade} emissiveIntensity={hover ? 0.6 : 0.2} />
    </mesh>
  );
}
