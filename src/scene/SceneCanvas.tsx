import { OrbitControls } from '@react-three/drei';
import { Canvas, useFrame, useThree } from '@react-three/fiber';
import { type ReactNode, useEffect } from 'react';
import { Object3D } from 'three';
import { advancePlaying, useStore } from '../state/store';
import { PALETTE } from './palette';
import { registerView } from './view';

// z is up in every 3D view (DESIGN.md, Conventions). Set before any object is made.
Object3D.DEFAULT_UP.set(0, 0, 1);

/** Redraws on any store change: the canvas renders on demand, not in a busy loop. */
function InvalidateOnStoreChange() {
  const invalidate = useThree((s) => s.invalidate);
  useEffect(() => useStore.subscribe(() => invalidate()), [invalidate]);
  return null;
}

/** Advances the playing angle by speed × elapsed time, so playback is frame-rate independent. */
function Player() {
  useFrame((_, delta) => {
    // A long pause (a background tab) must not make the angle jump by a large step.
    advancePlaying(Math.min(delta, 0.1));
  });
  return null;
}

/** Hands the orbit controls to the view registry, for "reset view" and drag handles. */
function RegisterView() {
  const controls = useThree((s) => s.controls) as unknown as {
    enabled: boolean;
    reset(): void;
  } | null;
  const invalidate = useThree((s) => s.invalidate);
  useEffect(() => {
    registerView(controls, invalidate);
    return () => registerView(null, null);
  }, [controls, invalidate]);
  return null;
}

/** Marks <html data-ready="true"> once the first frame has been drawn, for tests and embeds. */
function ReadyMarker() {
  const gl = useThree((s) => s.gl);
  useEffect(() => {
    const hook = { memory: () => ({ ...gl.info.memory }), render: () => ({ ...gl.info.render }) };
    Object.defineProperty(window, '__qgDebug', { value: Object.freeze(hook), configurable: true });
  }, [gl]);
  useFrame(() => {
    if (document.documentElement.dataset.ready === 'true') return;
    requestAnimationFrame(() => {
      document.documentElement.dataset.ready = 'true';
    });
  });
  return null;
}

interface SceneCanvasProps {
  readonly children: ReactNode;
  readonly label: string;
  readonly fallback: ReactNode;
}

/**
 * The one WebGL canvas of the page. It renders on demand (frameloop "demand"), and every
 * frame while an angle plays. MSAA is off: in software WebGL it costs 3–5× the frame rate.
 */
export function SceneCanvas({ children, label, fallback }: SceneCanvasProps) {
  const playing = useStore((s) => s.playing.phi || s.playing.theta);
  return (
    <Canvas
      frameloop={playing ? 'always' : 'demand'}
      dpr={[1, 2]}
      gl={{ antialias: false, powerPreference: 'high-performance' }}
      camera={{ position: [3.1, -3.9, 2.4], fov: 38, near: 0.05, far: 100 }}
      fallback={fallback}
      aria-label={label}
      role="img"
    >
      <color attach="background" args={[PALETTE.background]} />
      <ambientLight intensity={1.4} />
      <directionalLight position={[3, -2, 5]} intensity={1.6} />
      <OrbitControls makeDefault enableDamping={false} minDistance={1.5} maxDistance={12} />
      <RegisterView />
      <InvalidateOnStoreChange />
      <Player />
      <ReadyMarker />
      {children}
    </Canvas>
  );
}
