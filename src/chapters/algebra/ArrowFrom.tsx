import { useRef } from 'react';
import { type Group, type Mesh, Quaternion, Vector3 } from 'three';
import type { Derived, Vec3 } from '../../quaternion';
import { SceneLabel } from '../../scene/SceneLabel';
import { useLabelObstacle } from '../../scene/useLabelObstacle';
import { useSceneColor } from '../../scene/useSceneColor';
import type { AppState } from '../../state/store';
import type { AlgebraState } from './state';
import { useAlgebraUpdate } from './useAlgebraUpdate';

const HEAD_LENGTH = 0.1;
const HEAD_RADIUS = 0.04;
/** Labels keep off this disc about the head's middle (it covers the whole cone). */
const HEAD_CLEARANCE = 0.07;
const SHAFT_RADIUS = 0.014;
/** Shorter than this, the arrow is a dot at its start: it has no direction to show. */
const MIN_LENGTH = 1e-6;

/** Tells the e2e tests' debug hook (screenDiscs) which meshes are arrowheads. */
const HEAD_TAG = { kind: 'arrowhead' } as const;
const UP = new Vector3(0, 1, 0);
const direction = new Vector3();
const orientation = new Quaternion();

export interface ArrowSpan {
  readonly from: Vec3;
  readonly vector: Vec3;
}

interface ArrowFromProps {
  readonly pick: (derived: Derived, state: AppState, algebra: AlgebraState) => ArrowSpan;
  readonly color: string;
  readonly label: string;
  readonly visible?: boolean;
  readonly thin?: boolean;
  /** Where the label sits: at the tip, or beside the middle (for arrows laid head to tail). */
  readonly labelAt?: 'tip' | 'middle';
}

/**
 * An arrow from a point (not only the origin), for laying vectors head to tail; the shared
 * Arrow draws from the origin. Updated in place, like every scene object.
 */
export function ArrowFrom(props: ArrowFromProps) {
  const { pick, color, label, visible = true, thin = false, labelAt = 'tip' } = props;
  const shade = useSceneColor(color);
  const root = useRef<Group>(null);
  const body = useRef<Group>(null);
  const shaft = useRef<Mesh>(null);
  const head = useRef<Mesh>(null);
  const tip = useRef<Group>(null);
  const dot = useRef<Mesh>(null);
  useLabelObstacle(head, HEAD_CLEARANCE);
  const width = thin ? 0.6 : 1;

  useAlgebraUpdate((derived, state, algebra) => {
    if (!root.current || !body.current || !shaft.current || !head.current) return;
    if (!tip.current || !dot.current) return;
    const { from, vector: v } = pick(derived, state, algebra);
    root.current.position.set(from.x, from.y, from.z);
    const len = Math.hypot(v.x, v.y, v.z);
    const degenerate = !(len > MIN_LENGTH);
    body.current.visible = !degenerate;
    dot.current.visible = degenerate;
    const at = labelAt === 'tip' ? 1 : 0.5;
    tip.current.position.set(v.x * at, v.y * at, v.z * at);
    if (degenerate) return;
    direction.set(v.x / len, v.y / len, v.z / len);
    body.current.quaternion.copy(orientation.setFromUnitVectors(UP, direction));
    const headLength = Math.min(HEAD_LENGTH, len * 0.5);
    const shaftLength = len - headLength;
    shaft.current.scale.set(width, Math.max(shaftLength, 1e-6), width);
    shaft.current.position.set(0, shaftLength / 2, 0);
    const k = headLength / HEAD_LENGTH;
    head.current.scale.set(k * width, k, k * width);
    head.current.position.set(0, shaftLength + headLength / 2, 0);
  });

  return (
    <group ref={root} visible={visible}>
      <group ref={body}>
        <mesh ref={shaft}>
          <cylinderGeometry args={[SHAFT_RADIUS, SHAFT_RADIUS, 1, 10]} />
          <meshLambertMaterial color={shade} />
        </mesh>
        <mesh ref={head} name={`arrowhead ${label}`} userData={HEAD_TAG}>
          <coneGeometry args={[HEAD_RADIUS, HEAD_LENGTH, 14]} />
          <meshLambertMaterial color={shade} />
        </mesh>
      </group>
      <mesh ref={dot} visible={false}>
        <sphereGeometry args={[0.03, 10, 8]} />
        <meshLambertMaterial color={shade} />
      </mesh>
      {/* Named, at its tip, for the e2e tests' debug hook (e2e/debug-hook.ts, arrowOnScreen). */}
      <group ref={tip} name={labelAt === 'tip' ? `tip ${label}` : undefined}>
        <SceneLabel color={color} text={label} />
      </group>
    </group>
  );
}
