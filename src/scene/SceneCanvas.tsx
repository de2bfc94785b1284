import { OrbitControls } from '@react-three/drei';
import { Canvas } from '@react-three/fiber';
import { type ReactNode, useSyncExternalStore } from 'react';
import { Object3D } from 'three';
import type { ChapterId } from '../state/chapters';
import { playheadHeld, subscribePlayheadHeld, subscribeSweep, sweeping } from '../state/playhead';
import { useStore } from '../state/store';
import { CAMERA_NEAR, MAX_CAMERA_DISTANCE, MIN_CAMERA_DISTANCE } from '../state/url';
import { AdaptiveResolution } from './AdaptiveResolution';
import { ContextLossWatch } from './ContextLossWatch';
import { DebugHook } from './DebugHook';
import { FramedCamera } from './FramedCamera';
import type { ChapterFraming } from './framing';
import { InvalidateOnStoreChange } from './InvalidateOnStoreChange';
import { LabelLayer } from './LabelLayer';
import { Player } from './Player';
import { PALETTE } from './palette';
import { ReadyMarker } from './ReadyMarker';
import { RegisterView } from './RegisterView';
import { BASE_FOV, ResponsiveFov } from './ResponsiveFov';
import { useSceneColor } from './useSceneColor';

// z is up in every 3D view (DESIGN.md, Conventions). Set before any object is made.
Object3D.DEFAULT_UP.set(0, 0, 1);

/** The e2e and bench builds set VITE_QG_DEBUG=1; a production build drops the debug hook. */
const WITH_DEBUG_HOOK = import.meta.env.VITE_QG_DEBUG === '1';

interface SceneCanvasProps {
  readonly children: ReactNode;
  readonly label: string;
  readonly fallback: ReactNode;
  /** The chapter whose scene is shown, and how its view is framed (FramedCamera). */
  readonly chapter?: ChapterId | undefined;
  readonly framing?: ChapterFraming | undefined;
}

/**
 * The one WebGL canvas of the page. It renders on demand (frameloop "demand"), and every
 * frame while an angle plays and the figure is on screen. MSAA is off: in software WebGL it costs 3–5× the frame rate.
 */
export function SceneCanvas({ children, label, fallback, chapter, framing }: SceneCanvasProps) {
  const angles = useStore((s) => s.playing.phi || s.playing.theta);
  // A chapter's sweep (the double cover's shrink) runs in the render loop too.
  const swept = useSyncExternalStore(subscribeSweep, sweeping) !== null;
  const playing = angles || swept;
  // Off screen (held), a playing angle stands still, and the canvas need not draw every frame.
  const held = useSyncExternalStore(subscribePlayheadHeld, playheadHeld);
  // Embedded in a slide, the wheel must scroll the host page, so the figure does not zoom.
  const embed = useStore((s) => s.embed);
  // The theme's background; an embed with bg=transparent draws none, and the canvas (made with
  // alpha, cleared to alpha 0) lets the host page show through, in PNG exports too.
  const background = useSceneColor(PALETTE.background);
  const transparent = useStore((s) => s.embed && s.transparent);
  return (
    <Canvas
      frameloop={playing && !held ? 'always' : 'demand'}
      dpr={[1, 2]}
      gl={{ antialias: false, alpha: true, powerPreference: 'high-performance' }}
      camera={{ position: [3.1, -3.9, 2.4], fov: BASE_FOV, near: CAMERA_NEAR, far: 100 }}
      fallback={fallback}
      // R3F measures its box through react-use-measure, whose ResizeObserver calls back through
      // the 50 ms scroll debounce: the first frame waited 50 ms for its size. Measured at once
      // instead; page scroll is not tracked, as pointer events use offsets within the canvas.
      resize={{ scroll: false, debounce: 0 }}
      aria-label={label}
      role="img"
    >
      {!transparent && <color key={background} attach="background" args={[background]} />}
      <ambientLight intensity={1.4} />
      <directionalLight position={[3, -2, 5]} intensity={1.6} />
      {/* The view orbits about the origin, where every chapter's figure is, and dollies within
          bounds: with no pan, no drag (right-drag, Shift-drag, two fingers) can move the figure
          out of view, and the camera's position (the link's cam=) is the whole view. Where it
          starts is FramedCamera's choice. */}
      <OrbitControls
        makeDefault
        enableDamping={false}
        enablePan={false}
        enableZoom={!embed}
        minDistance={MIN_CAMERA_DISTANCE}
        maxDistance={MAX_CAMERA_DISTANCE}
      />
      <ResponsiveFov />
      <RegisterView />
      <FramedCamera chapter={chapter} framing={framing} />
      <ContextLossWatch />
      <InvalidateOnStoreChange />
      <Player />
      <AdaptiveResolution playing={playing} />
      {WITH_DEBUG_HOOK && <DebugHook />}
      {/* The page is ready once the chapter's scene is drawn, not an empty canvas before it. */}
      {chapter !== undefined && <ReadyMarker />}
      <LabelLayer />
      {children}
    </Canvas>
  );
}
