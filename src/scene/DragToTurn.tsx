import type { ThreeEvent } from '@react-three/fiber';
import { type ReactNode, useRef, useState } from 'react';
import { type Group, Sphere, Vector3 } from 'three';
import { type Quat, type Vec3, vec3 } from '../quaternion';
import { useStore } from '../state/store';
import { SceneLabel } from './SceneLabel';
import { trackballTurn } from './trackball';
import { setOrbitEnabled } from './view';

interface DragToTurnProps {
  /** The radius of the trackball about the group's origin, a little over the object's. */
  readonly radius: number;
  /** A drag starts: the orientation it turns (a unit quaternion), or null to refuse the drag. */
  readonly begin: () => Quat | null;
  /** The orientation now: the one at `begin`, turned by the drag so far. */
  readonly turn: (q: Quat) => void;
  /** Shown beside the object while the pointer is over it, e.g. "drag to turn q₁". */
  readonly hint: string;
  readonly color: string;
  readonly children: ReactNode;
}

const hit = new Vector3();
const center = new Vector3();
const sphere = new Sphere();

/**
 * An object that turns when dragged, as a trackball: the pointer's point on a sphere about the
 * object (or, off the sphere, the nearest point of its rim) is carried from where the drag began
 * to where it is, and the orientation is turned by the shortest turn between the two, applied
 * after the one at `begin`. The camera does not orbit during the drag.
 */
export function DragToTurn({ radius, begin, turn, hint, color, children }: DragToTurnProps) {
  const group = useRef<Group>(null);
  const drag = useRef<{ readonly from: Vec3; readonly start: Quat } | null>(null);
  const [hover, setHover] = useState(false);
  const locked = useStore((s) => s.locked);

  /** The pointer's trackball point, relative to the object's origin in its parent's terms. */
  const pointOf = (e: ThreeEvent<PointerEvent>): Vec3 | null => {
    const g = group.current;
    if (!g) return null;
    g.getWorldPosition(center);
    sphere.set(center, radius);
    if (!e.ray.intersectSphere(sphere, hit)) {
      e.ray.closestPointToPoint(center, hit);
      hit.sub(center).setLength(radius).add(center);
    }
    g.worldToLocal(hit);
    return hit.lengthSq() > 0 ? vec3(hit.x, hit.y, hit.z) : null;
  };

  const end = (e: ThreeEvent<PointerEvent>) => {
    if (!drag.current) return;
    drag.current = null;
    setOrbitEnabled(true);
    (e.target as Element).releasePointerCapture?.(e.pointerId);
  };

  return (
    <group
      ref={group}
      onPointerDown={(e) => {
        if (locked) return;
        e.stopPropagation();
        const from = pointOf(e);
        const start = from ? begin() : null;
        if (!from || !start) return;
        drag.current = { from, start };
        setOrbitEnabled(false);
        (e.target as Element).setPointerCapture?.(e.pointerId);
      }}
      onPointerMove={(e) => {
        const d = drag.current;
        if (!d) return;
        e.stopPropagation();
        const to = pointOf(e);
        if (to) turn(trackballTurn(d.start, d.from, to));
      }}
      onPointerUp={end}
      onPointerCancel={end}
      onPointerOver={() => setHover(true)}
      onPointerOut={() => setHover(false)}
    >
      {children}
      {!locked && hover && (
        <SceneLabel text={hint} color={color} priority={9} offset={[radius, radius, 0]} />
      )}
    </group>
  );
}
