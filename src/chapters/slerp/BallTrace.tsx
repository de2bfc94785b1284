import { useRef } from 'react';
import type { Group } from 'three';
import type { Vec3 } from '../../quaternion';
import { type BallPath, writePoints } from '../../scene/ballPath';
import { MarkerDot } from '../../scene/MarkerDot';
import { SceneLabel } from '../../scene/SceneLabel';
import { TraceLine } from '../../scene/TraceLine';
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
  /** The moving point's dot: a cage drawn round another way's point, which may share its place. */
  readonly dot?: { readonly radius: number; readonly wireframe: boolean };
}

const DOT = { radius: 0.045, wireframe: false } as const;

/**
 * One more path of the ball of rotations beside scene/RotationBall's: its pieces (cut where it
 * passes 180°), and its current point, a small dot updated in place with its label.
 */
export function BallTrace(props: BallTraceProps) {
  const { path, point, label, color, line = true, opacity = 1, width = 2, dot: look = DOT } = props;
  const dot = useRef<Group>(null);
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
        <MarkerDot name={label} color={color} radius={look.radius} wireframe={look.wireframe} />
        <SceneLabel text={label} color={color} priority={2} />
      </group>
    </group>
  );
}

/** The ends' cages are the largest: every way's point sits inside one at t = 0 and 1. */
const END_RADIUS = 0.1;

/** A fixed point of the ball with its label (the ends q₀ and q₁). */
export function BallMark({ at, label, color }: { at: Vec3; label: string; color: string }) {
  return (
    <group position={[at.x, at.y, at.z]}>
      <MarkerDot name={label} color={color} radius={END_RADIUS} wireframe />
      <SceneLabel text={label} color={color} priority={3} />
    </group>
  );
}
