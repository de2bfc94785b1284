import { useEffect, useMemo, useRef } from 'react';
import { CylinderGeometry, type Group, type Mesh, TorusGeometry } from 'three';
import { useT } from '../../components/useT';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { SceneLabel } from '../../scene/SceneLabel';
import { TurnedSolid } from '../../scene/TurnedSolid';
import { useSceneColor } from '../../scene/useSceneColor';
import { useSceneUpdate } from '../../scene/useSceneUpdate';
import type { AppState } from '../../state/store';
import { useStore } from '../../state/store';
import { ANGLE_SYMBOLS, AXIS_COLORS, LOCK_COLOR } from './colors';
import { type AxisLetter, DIE, eulerModel, ringSequence } from './model';
import { eulerState } from './state';

const ORIGIN = { x: 0, y: 0, z: 0 };
const modelOf = (s: AppState) => eulerModel(eulerState.of(s));
/** The rings' tube, and how far each axle reaches beyond its ring. */
const TUBE = 0.03;
const AXLE_BEYOND = 0.18;

interface RingProps {
  readonly index: 0 | 1 | 2;
  readonly letter: AxisLetter;
  readonly radius: number;
  readonly highlighted: boolean;
  readonly label: string;
}

/**
 * One gimbal ring, square to the axis it turns about, with its axle along that axis and a
 * marker that shows how far it has turned. Its pose comes from the model (the core's
 * quaternions); only the group's orientation and the marker's place change as angles move.
 */
function Ring({ index, letter, radius, highlighted, label }: RingProps) {
  const color = highlighted ? LOCK_COLOR : AXIS_COLORS[letter];
  const shade = useSceneColor(color);
  const pose = useRef<Group>(null);
  const marker = useRef<Mesh>(null);
  const ring = useMemo(
    () => new TorusGeometry(radius, highlighted ? TUBE * 1.6 : TUBE, 12, 120),
    [radius, highlighted],
  );
  const axle = useMemo(() => {
    const g = new CylinderGeometry(0.012, 0.012, 2 * (radius + AXLE_BEYOND), 8);
    g.rotateX(Math.PI / 2);
    return g;
  }, [radius]);
  useEffect(() => () => ring.dispose(), [ring]);
  useEffect(() => () => axle.dispose(), [axle]);
  useSceneUpdate((_d, state) => {
    const r = modelOf(state).rings[index];
    pose.current?.quaternion.set(r.pose.x, r.pose.y, r.pose.z, r.pose.w);
    marker.current?.position.set(r.marker.x, r.marker.y, r.marker.z);
  });
  return (
    <group>
      <group ref={pose}>
        <mesh geometry={ring}>
          <meshLambertMaterial color={shade} emissive={shade} emissiveIntensity={0.35} />
        </mesh>
        <mesh geometry={axle}>
          <meshBasicMaterial color={shade} transparent opacity={0.7} />
        </mesh>
      </group>
      <mesh ref={marker} name={`ring ${label}`}>
        <sphereGeometry args={[0.07, 16, 12]} />
        <meshLambertMaterial color={shade} emissive={shade} emissiveIntensity={0.35} />
        <SceneLabel text={label} color={color} priority={2} />
      </mesh>
    </group>
  );
}

/**
 * Three nested gimbal rings, outer to inner in the sequence of the turns, and the die in the
 * inner one, turned by the orientation they make. At the lock the outer and inner rings (which
 * then lie in one plane, their axles on one line) are drawn thicker in the highlight colour.
 */
export function EulerScene() {
  const t = useT();
  const show = useStore((s) => s.show);
  const order = eulerState.use((s) => s.order);
  const frame = eulerState.use((s) => s.frame);
  const locked = eulerState.useLive((s) => eulerModel(s).locked);
  const rings = ringSequence(order, frame);
  const radii = eulerModel(eulerState.get()).rings.map((r) => r.radius);
  return (
    <group>
      <CoordinateAxes visible={show.axes} />
      {rings.map(([letter, angleIndex], k) => (
        <Ring
          key={`${angleIndex}-${letter}`}
          index={k as 0 | 1 | 2}
          letter={letter}
          radius={radii[k] ?? 1}
          highlighted={locked && k !== 1}
          label={t('euler.ring.label', { symbol: ANGLE_SYMBOLS[angleIndex], axis: letter })}
        />
      ))}
      <TurnedSolid model={DIE} pick={(_d, s) => ({ rotation: modelOf(s).rotation, at: ORIGIN })} />
    </group>
  );
}
