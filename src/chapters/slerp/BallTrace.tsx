import { useRef } from 'react';
import type { Group } from 'three';
import type { Vec3 } from '../../quaternion';
import { type BallPath, writePoints } from '../../scene/ballPath';
import { SceneLabel } from '../../scene/SceneLabel';
import { TraceLine } from '../../scene/TraceLine';
import { useSceneColor } from '../../scene/useSceneColor';
import { useSceneUpdate } from '../../scene/useSceneUpdate';
import type { AppState } from '../../state/store';

const MAX_PIECES = 4;
const PIECE_CAPACITY = 400;

interface BallTraceProps {
  /** The path in the ball (drawn when `line`), and the moving point with its label. */
  readonly path: (state: AppState) => BallPath;
  readonly point: (state: AppState) => Vec3;
  readonly label: string;
  readonly color: string;
  readonly line?: boolean;
  readonly opacity?: number;
  readonly width?: number;
}

/**
 * One more path of the ball of rotations beside scene/RotationBall's: its pieces (cut where it
 * passes 180°), and its current point, a small dot updated in place with its label.
 */
export function BallTrace(props: BallTraceProps) {
  const { path, point, label, color, line = true, opacity = 1, width = 2 } = props;
  const dot = useRef<Group>(null);
  const shade = useSceneColor(color);
  useSceneUpdate((_d, state) => {
    const v = point(state);
    dot.current?.position.set(v.x, v.y, v.z);
  });
  return (
    <group>
      {line &&
        Array.from({ length: MAX_PIECES }, (_, k) => (
          <TraceLine
            // biome-ignore lint/suspicious/noArrayIndexKey: a fixed list of line slots
            key={k}
            capacity={PIECE_CAPACITY}
            color={color}
            width={width}
            opacity={opacity}
            fill={(out, _d, s) => writePoints(out, path(s).pieces[k] ?? [])}
          />
        ))}
      <group ref={dot}>
        <mesh>
          <sphereGeometry args={[0.045, 12, 8]} />
          <meshBasicMaterial color={shade} />
        </mesh>
        <SceneLabel text={label} color={color} priority={2} offset={[0, 0, 0.07]} />
      </group>
    </group>
  );
}

/** A fixed point of the ball with its label (the ends q₀ and q₁). */
export function BallMark({ at, label, color }: { at: Vec3; label: string; color: string }) {
  const shade = useSceneColor(color);
  return (
    <group position={[at.x, at.y, at.z]}>
      <mesh>
        <sphereGeometry args={[0.055, 12, 8]} />
        <meshBasicMaterial color={shade} wireframe />
      </mesh>
      <SceneLabel text={label} color={color} priority={3} />
    </group>
  );
}
