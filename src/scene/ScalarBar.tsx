import { useFrame } from '@react-three/fiber';
import { useRef } from 'react';
import { DoubleSide, type Group, type Mesh, Quaternion } from 'three';
import type { Derived, Quat } from '../quaternion';
import { type AppState, useStore } from '../state/store';
import { PALETTE } from './palette';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';

/** Half the track's length: the bar of a scalar part ±1 reaches this far, in scene units. */
export const BAR_SCALE = 0.22;
/** How far beside the tip the track stands, towards the right of the screen. */
const SIDE = 0.1;
const BAR_WIDTH = 0.03;
const TRACK_WIDTH = 0.008;
const TICK_WIDTH = 0.06;

/**
 * The bars are opaque, but are drawn as translucent at full opacity, double-sided in one pass:
 * the parameters of the translucent cylinder and cone, so all of them share one shader program
 * and the first frame compiles none for the bars (`npm run bench -- --only programs`). They are
 * drawn first among the translucent objects (BEFORE_TRANSLUCENT), as opaque objects are, so that
 * the surfaces are still laid over them where they pass in front.
 */
const SHARED_PROGRAM = { transparent: true, side: DoubleSide, forceSinglePass: true } as const;
/** Below the surfaces' renderOrder (−1), which are the first of the translucent objects. */
const BEFORE_TRANSLUCENT = -2;

// Scratch objects at module scope: the per-frame path allocates nothing.
const parentTurn = new Quaternion();

/** Where the bar of a scalar part `w` runs, in the track's units: from 0 to w · BAR_SCALE. */
export function scalarBarSpan(w: number): { readonly center: number; readonly length: number } {
  const clamped = Math.max(-1, Math.min(1, Number.isFinite(w) ? w : 0));
  return { center: (clamped * BAR_SCALE) / 2, length: Math.abs(clamped) * BAR_SCALE };
}

interface ScalarBarProps {
  /** The quaternion whose scalar part the bar shows, beside the tip of its vector part. */
  readonly pick: (derived: Derived, state: AppState) => Quat;
  readonly color: string;
  /** Shown when true and the `scalar` toggle is on. */
  readonly visible?: boolean;
}

/**
 * The scalar part of a quaternion drawn beside its arrow: a short upright track (from −1 to +1,
 * with a tick at 0) just right of the arrow's tip, and a bar in the arrow's colour from 0 to
 * q₀. The track faces the camera, so "up" is always +q₀. As an angle plays, the bar follows in
 * place (useSceneUpdate), so the part along n can be seen trading with the scalar part.
 */
export function ScalarBar({ pick, color, visible = true }: ScalarBarProps) {
  const anchor = useRef<Group>(null);
  const facing = useRef<Group>(null);
  const bar = useRef<Mesh>(null);
  const shown = useStore((s) => s.show.scalar);
  // three.js takes colour values, not the CSS variables PALETTE names.
  const trackColor = useSceneColor(PALETTE.path);
  const tickColor = useSceneColor(PALETTE.axis);
  const barColor = useSceneColor(color);

  useSceneUpdate((derived, state) => {
    const q = pick(derived, state);
    anchor.current?.position.set(q.x, q.y, q.z);
    const span = scalarBarSpan(q.w);
    if (!bar.current) return;
    bar.current.visible = span.length > 1e-4;
    bar.current.scale.set(BAR_WIDTH, Math.max(span.length, 1e-6), 1);
    bar.current.position.set(SIDE, span.center, 0.001);
  });

  // Face the camera: the track's own turn undoes its parents' and takes the camera's.
  useFrame(({ camera }) => {
    const a = anchor.current;
    const f = facing.current;
    if (!a || !f) return;
    a.getWorldQuaternion(parentTurn);
    f.quaternion.copy(parentTurn.invert().multiply(camera.quaternion));
  });

  return (
    <group ref={anchor} visible={visible && shown}>
      <group ref={facing}>
        <mesh
          position={[SIDE, 0, 0]}
          scale={[TRACK_WIDTH, 2 * BAR_SCALE, 1]}
          renderOrder={BEFORE_TRANSLUCENT}
        >
          <planeGeometry />
          <meshBasicMaterial color={trackColor} {...SHARED_PROGRAM} />
        </mesh>
        <mesh
          position={[SIDE, 0, 0]}
          scale={[TICK_WIDTH, TRACK_WIDTH, 1]}
          renderOrder={BEFORE_TRANSLUCENT}
        >
          <planeGeometry />
          <meshBasicMaterial color={tickColor} {...SHARED_PROGRAM} />
        </mesh>
        <mesh ref={bar} scale={[BAR_WIDTH, 1, 1]} renderOrder={BEFORE_TRANSLUCENT}>
          <planeGeometry />
          <meshBasicMaterial color={barColor} {...SHARED_PROGRAM} />
        </mesh>
      </group>
    </group>
  );
}

/** The scalar parts of q, p and qp beside their arrows: the bars of the product chapters. */
export function ProductScalarBars() {
  return (
    <>
      <ScalarBar color={PALETTE.q} pick={(d) => d.q} />
      <ScalarBar color={PALETTE.p} pick={(d) => d.p} />
      <ScalarBar color={PALETTE.product} pick={(d) => d.qp} />
    </>
  );
}
