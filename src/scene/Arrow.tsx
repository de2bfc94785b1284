import { useRef } from 'react';
import { type Group, type Mesh, Quaternion, Vector3 } from 'three';
import type { Derived, Vec3 } from '../quaternion';
import type { AppState } from '../state/store';
import { SceneLabel } from './SceneLabel';
import { useLabelObstacle } from './useLabelObstacle';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';

const HEAD_LENGTH = 0.12;
const HEAD_RADIUS = 0.045;
/** Labels keep off this disc about the head's middle: it covers the whole cone, tip included. */
const HEAD_CLEARANCE = 0.08;
const SHAFT_RADIUS = 0.016;
/** Shorter than this, an arrow is drawn as a dot at the origin: it has no direction to show. */
const MIN_LENGTH = 1e-6;

// Scratch objects at module scope: the per-frame path allocates nothing.
/** Tells the e2e tests' debug hook (screenDiscs) which meshes are arrowheads. */
const HEAD_TAG = { kind: 'arrowhead' } as const;
const UP = new Vector3(0, 1, 0);
const direction = new Vector3();
const orientation = new Quaternion();

interface ArrowProps {
  /** Which vector of the derived geometry this arrow shows. */
  readonly pick: (derived: Derived, state: AppState) => Vec3;
  readonly color: string;
  readonly label: string;
  readonly visible?: boolean;
}

/** An arrow from the origin to a vector's tip, with a label at the tip (named `tip <label>`). */
export function Arrow({ pick, color, label, visible = true }: ArrowProps) {
  const shade = useSceneColor(color);
  const body = useRef<Group>(null);
  const shaft = useRef<Mesh>(null);
  const head = useRef<Mesh>(null);
  const tip = useRef<Group>(null);
  const dot = useRef<Mesh>(null);
  useLabelObstacle(head, HEAD_CLEARANCE);

  useSceneUpdate((derived, state) => {
    if (!body.current || !shaft.current || !head.current || !tip.current || !dot.current) return;
    const v = pick(derived, state);
    const len = Math.hypot(v.x, v.y, v.z);
    const degenerate = !(len > MIN_LENGTH);
    body.current.visible = !degenerate;
    dot.current.visible = degenerate;
    tip.current.position.set(v.x, v.y, v.z);
    if (degenerate) return;
    direction.set(v.x / len, v.y / len, v.z / len);
    body.current.quaternion.copy(orientation.setFromUnitVectors(UP, direction));
    // A very short arrow keeps a head in proportion rather than poking out backwards.
    const headLength = Math.min(HEAD_LENGTH, len * 0.5);
    const shaftLength = len - headLength;
    shaft.current.scale.set(1, Math.max(shaftLength, 1e-6), 1);
    shaft.current.position.set(0, shaftLength / 2, 0);
    head.current.scale.set(
      headLength / HEAD_LENGTH,
      headLength / HEAD_LENGTH,
      headLength / HEAD_LENGTH,
    );
    head.current.position.set(0, shaftLength + headLength / 2, 0);
  });

  return (
    <group visible={visible}>
      <group ref={body}>
        <mesh ref={shaft}>
          <cylinderGeometry args={[SHAFT_RADIUS, SHAFT_RADIUS, 1, 12]} />
          <meshLambertMaterial color={shade} />
        </mesh>
        <mesh ref={head} name={`arrowhead ${label}`} userData={HEAD_TAG}>
          <coneGeometry args={[HEAD_RADIUS, HEAD_LENGTH, 16]} />
          <meshLambertMaterial color={shade} />
        </mesh>
      </group>
      <mesh ref={dot} visible={false}>
        <sphereGeometry args={[0.035, 12, 8]} />
        <meshLambertMaterial color={shade} />
      </mesh>
      {/* Named for the e2e tests' debug hook (e2e/debug-hook.ts: worldPoint, arrowOnScreen). */}
      <group ref={tip} name={`tip ${label}`}>
        <SceneLabel color={color} text={label} priority={3} />
      </group>
    </group>
  );
}
