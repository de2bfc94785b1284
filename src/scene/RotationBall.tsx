import { useRef } from 'react';
import type { Group } from 'three';
import type { Derived, Vec3 } from '../quaternion';
import type { AppState } from '../state/store';
import { type BallPath, writePoints } from './ballPath';
import { MarkerDot } from './MarkerDot';
import { PALETTE } from './palette';
import { SceneLabel } from './SceneLabel';
import { TraceLine } from './TraceLine';
import { UnitSphere } from './UnitSphere';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';

/** Pieces of a path drawn (a path passes 180° at most this many times, less one). */
const MAX_PIECES = 4;
const PIECE_CAPACITY = 400;

interface RotationBallProps {
  /** The path of rotations drawn in the ball (./ballPath.ts). */
  readonly path: (derived: Derived, state: AppState) => BallPath;
  /** The current rotation as a point of the ball. */
  readonly point: (derived: Derived, state: AppState) => Vec3;
  /** Labels: the current point, and its opposite point when it is on the surface. */
  readonly pointLabel: string;
  readonly antipodeLabel: string;
  readonly color: string;
  readonly pathColor?: string;
  readonly visible?: boolean;
}

function Dot({ at, color, radius = 0.05 }: { at: Vec3; color: string; radius?: number }) {
  const shade = useSceneColor(color);
  return (
    <mesh position={[at.x, at.y, at.z]}>
      <sphereGeometry args={[radius, 12, 8]} />
      <meshBasicMaterial color={shade} />
    </mesh>
  );
}

/** Where on the surface a point counts as standing there (its opposite point is then marked). */
const ON_SURFACE = 1 - 1e-6;

/**
 * The ball of rotations (DESIGN.md, item 12): the rotation by α about n is the point (α/π) n of
 * the unit ball (its boundary drawn as a wire sphere), the identity at the centre. A path of
 * rotations is drawn in pieces; where it reaches the surface it comes back in at the opposite
 * point, the same rotation, and the jump is drawn as a thin faint chord with both ends marked.
 * The current rotation is a dot that moves in place; on the surface its opposite point is
 * marked too. Lines and small opaque dots only (no translucent surface).
 */
export function RotationBall(props: RotationBallProps) {
  const { path, point, pointLabel, antipodeLabel, color, pathColor = PALETTE.trace } = props;
  const { visible = true } = props;
  const current = useRef<Group>(null);
  const opposite = useRef<Group>(null);
  const jumpEnds = useRef<(Group | null)[]>([]);
  const shade = useSceneColor(color);
  useSceneUpdate((derived, state) => {
    const v = point(derived, state);
    current.current?.position.set(v.x, v.y, v.z);
    if (opposite.current) {
      opposite.current.position.set(-v.x, -v.y, -v.z);
      opposite.current.visible = Math.hypot(v.x, v.y, v.z) >= ON_SURFACE;
    }
    const { jumps } = path(derived, state);
    jumpEnds.current.forEach((end, k) => {
      if (!end) return;
      const jump = jumps[k >> 1];
      end.visible = jump !== undefined;
      const at = jump?.[k & 1];
      if (at) end.position.set(at.x, at.y, at.z);
    });
  });
  return (
    <group visible={visible}>
      <UnitSphere />
      <Dot at={{ x: 0, y: 0, z: 0 }} color={PALETTE.axis} radius={0.03} />
      {Array.from({ length: MAX_PIECES }, (_, k) => (
        <TraceLine
          // biome-ignore lint/suspicious/noArrayIndexKey: a fixed list of line slots
          key={k}
          capacity={PIECE_CAPACITY}
          color={pathColor}
          width={3}
          fill={(out, d, s) => writePoints(out, path(d, s).pieces[k] ?? [])}
        />
      ))}
      {Array.from({ length: MAX_PIECES - 1 }, (_, k) => (
        <TraceLine
          // biome-ignore lint/suspicious/noArrayIndexKey: a fixed list of line slots
          key={k}
          capacity={2}
          color={pathColor}
          width={1}
          opacity={0.6}
          fill={(out, d, s) => writePoints(out, path(d, s).jumps[k] ?? [])}
        />
      ))}
      {Array.from({ length: 2 * (MAX_PIECES - 1) }, (_, k) => (
        <group
          // biome-ignore lint/suspicious/noArrayIndexKey: a fixed list of marker slots
          key={k}
          ref={(g) => {
            jumpEnds.current[k] = g;
          }}
        >
          <mesh>
            <sphereGeometry args={[0.04, 10, 6]} />
            <meshBasicMaterial color={shade} wireframe />
          </mesh>
        </group>
      ))}
      <group ref={current}>
        <MarkerDot name={pointLabel} color={color} radius={0.06} />
        <SceneLabel text={pointLabel} color={color} priority={3} />
      </group>
      <group ref={opposite}>
        <MarkerDot name={antipodeLabel} color={color} radius={0.06} wireframe />
        <SceneLabel text={antipodeLabel} color={color} priority={2} />
      </group>
    </group>
  );
}
