import type { ThreeEvent } from '@react-three/fiber';
import { useRef, useState } from 'react';
import { type Group, type Mesh, Sphere, Vector3 } from 'three';
import { translate } from '../i18n';
import type { Derived, Vec3 } from '../quaternion';
import { setAxis, useStore } from '../state/store';
import { AxisKeys } from './AxisKeys';
import { KnobLine } from './KnobLine';
import { SceneLabel } from './SceneLabel';
import { useLabelObstacle } from './useLabelObstacle';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';
import { setOrbitEnabled } from './view';

/** The handle sits on the axis at this distance from the origin; dragging keeps it on that sphere. */
const RADIUS = 1.2;
/** Labels keep off this disc about the knob (a little over its radius when hovered). */
const CLEARANCE = 0.085;
const sphere = new Sphere(new Vector3(), RADIUS);
const hit = new Vector3();
/** Tells the e2e tests' debug hook (screenDiscs) which meshes are handles. */
const HANDLE_TAG = { kind: 'handle' } as const;

interface AxisHandleProps {
  readonly which: 'n' | 'm';
  readonly pick: (derived: Derived) => Vec3;
  readonly color: string;
  /** The knob's name, e.g. "axis n of q". */
  readonly label: string;
}

/**
 * A knob at the tip of an axis, on a thin line from the origin, that can be dragged over a
 * sphere to turn the axis. Hovered or focused, it says what it does; focused (Tab), the arrow
 * keys turn it. The sliders and the typed axis do the same; this is the direct path.
 */
export function AxisHandle({ which, pick, color, label }: AxisHandleProps) {
  const shade = useSceneColor(color);
  const knob = useRef<Mesh>(null);
  const dragging = useRef(false);
  const [hover, setHover] = useState(false);
  const [focused, setFocused] = useState(false);
  const lang = useStore((s) => s.lang);
  // A locked figure's axes do not turn: its knob offers no hint and no keys.
  const locked = useStore((s) => s.locked);
  useLabelObstacle(knob, CLEARANCE);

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
    <>
      <KnobLine pick={pick} length={RADIUS} color={color} />
      <mesh
        ref={knob}
        name={label}
        userData={HANDLE_TAG}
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
        <sphereGeometry args={[hover || focused ? 0.07 : 0.055, 16, 12]} />
        <meshLambertMaterial
          color={shade}
          emissive={shade}
          emissiveIntensity={hover || focused ? 0.6 : 0.2}
        />
        {!locked && (hover || focused) && (
          <SceneLabel text={translate(lang, `handle.hint.${which}`)} color={color} priority={9} />
        )}
      </mesh>
      {!locked && (
        <AxisKeys
          knob={knob}
          which={which}
          pick={pick}
          name={translate(lang, `handle.keys.${which}`)}
          onFocusChange={setFocused}
        />
      )}
    </>
  );
}
