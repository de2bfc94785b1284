import { OrbitControls } from '@react-three/drei';
import { Canvas, useFrame, useThree } from '@react-three/fiber';
import { type ReactNode, useEffect, useLayoutEffect, useRef } from 'react';
import { type EventDispatcher, Object3D, Vector3 } from 'three';
import type { Vec3 } from '../quaternion';
import { usePageStatus } from '../state/status';
import { advancePlaying, setCamera, useStore } from '../state/store';
import { MAX_CAMERA_DISTANCE, MIN_CAMERA_DISTANCE } from '../state/url';
import { PALETTE } from './palette';
import { ResolutionGovernor } from './resolutionGovernor';
import { registerView } from './view';

// z is up in every 3D view (DESIGN.md, Conventions). Set before any object is made.
Object3D.DEFAULT_UP.set(0, 0, 1);

/** Redraws on any store change: the canvas renders on demand, not in a busy loop. */
function InvalidateOnStoreChange() {
  const invalidate = useThree((s) => s.invalidate);
  useEffect(() => useStore.subscribe(() => invalidate()), [invalidate]);
  return null;
}

/** The narrowest horizontal field of view, degrees: a tall phone screen still shows the figure. */
const MIN_HORIZONTAL_FOV = 44;
const BASE_FOV = 38;

/** Widens the vertical field of view on narrow canvases, so nothing is cut at the sides. */
function ResponsiveFov() {
  const camera = useThree((s) => s.camera);
  const aspect = useThree((s) => s.size.width / Math.max(s.size.height, 1));
  useEffect(() => {
    if (!('fov' in camera)) return;
    const half = (MIN_HORIZONTAL_FOV * Math.PI) / 360;
    const needed = (2 * Math.atan(Math.tan(half) / aspect) * 180) / Math.PI;
    camera.fov = Math.min(Math.max(BASE_FOV, needed), 100);
    camera.updateProjectionMatrix();
  }, [camera, aspect]);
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

/**
 * What the last playback learned: the scale that held the budget, and whether a step above it
 * failed. The next playback starts from there rather than learning the machine again.
 */
const learned = { scale: 1, capped: false };

/**
 * Dynamic resolution while an angle plays (see resolutionGovernor.ts). At rest the frame is
 * drawn at full resolution again, so a paused figure, a screenshot and a PNG export are always
 * sharp. Labels are DOM text and keep their sharpness throughout.
 */
function AdaptiveResolution({ playing }: { readonly playing: boolean }) {
  const setDpr = useThree((s) => s.setDpr);
  const initial = useThree((s) => s.viewport.initialDpr);
  const governor = useRef<ResolutionGovernor | null>(null);
  useEffect(() => {
    governor.current = playing ? new ResolutionGovernor(learned.scale, learned.capped) : null;
    setDpr(initial * (playing ? learned.scale : 1));
  }, [playing, initial, setDpr]);
  useFrame(() => {
    const g = governor.current;
    if (!g) return;
    const scale = g.frame(performance.now());
    if (scale === null) return;
    learned.scale = scale;
    learned.capped = g.isCapped;
    setDpr(initial * scale);
  });
  return null;
}

type Controls = { enabled: boolean; reset(): void; update(): void } & EventDispatcher<{
  end: object;
}>;

/**
 * Hands the controls and renderer to the view registry (reset view, export, drag handles), and
 * keeps the camera and the store in step: a finished orbit is written to the store (and so to the
 * link), and a camera from the link or a lecture step is applied.
 */
function RegisterView() {
  const controls = useThree((s) => s.controls) as unknown as Controls | null;
  const { gl, scene, camera, invalidate } = useThree();
  useEffect(() => {
    registerView({ controls, gl, scene, camera, invalidate });
    if (!controls) return () => registerView(null);
    const apply = (c: Vec3 | null) => {
      if (!c || camera.position.distanceToSquared(new Vector3(c.x, c.y, c.z)) < 1e-10) return;
      camera.position.set(c.x, c.y, c.z);
      controls.update();
      invalidate();
    };
    apply(useStore.getState().camera);
    const unsubscribe = useStore.subscribe((s, prev) => {
      if (s.camera !== prev.camera) apply(s.camera);
    });
    const onEnd = () => {
      const { x, y, z } = camera.position;
      setCamera({ x, y, z });
    };
    controls.addEventListener('end', onEnd);
    return () => {
      unsubscribe();
      controls.removeEventListener('end', onEnd);
      registerView(null);
    };
  }, [controls, gl, scene, camera, invalidate]);
  return null;
}

/**
 * A lost WebGL context (a driver reset, too many contexts) is said in words, and when the browser
 * restores it, three rebuilds its GPU state and the scene is drawn again by itself.
 */
function ContextLossWatch() {
  const gl = useThree((s) => s.gl);
  const invalidate = useThree((s) => s.invalidate);
  const get = useThree((s) => s.get);
  useEffect(() => {
    const canvas = gl.domElement;
    const lost = () => usePageStatus.setState({ contextLost: true });
    const restored = () => {
      usePageStatus.setState({ contextLost: false });
      // three rebuilds its GL state on restore (its own listener ran first) but not the
      // viewport, which falls back to the drawing buffer's size. setSize rounds a fractional
      // CSS size (704.6 px tall, say) where the buffer floors it, so the restored scene was drawn
      // one pixel lower than before: set the viewport as setSize set it.
      const { width, height } = get().size;
      gl.setViewport(0, 0, width, height);
      invalidate();
    };
    canvas.addEventListener('webglcontextlost', lost);
    canvas.addEventListener('webglcontextrestored', restored);
    return () => {
      canvas.removeEventListener('webglcontextlost', lost);
      canvas.removeEventListener('webglcontextrestored', restored);
    };
  }, [gl, invalidate, get]);
  return null;
}

/** Marks <html data-ready="true"> once the first frame has been drawn, for tests and embeds. */
function ReadyMarker() {
  const gl = useThree((s) => s.gl);
  const invalidate = useThree((s) => s.invalidate);
  const scene = useThree((s) => s.scene);
  // A layout effect: in place before the first frame (and so before data-ready) is drawn.
  useLayoutEffect(() => {
    const hook = {
      memory: () => ({ ...gl.info.memory }),
      render: () => ({ ...gl.info.render }),
      /** The shader programs compiled so far, as `material type:cache key`. */
      programs: () => (gl.info.programs ?? []).map((p) => `${p.name}:${p.cacheKey}`),
      /** The canvas's pixel ratio now (it drops while an angle plays on a slow machine). */
      pixelRatio: () => gl.getPixelRatio(),
      /** How many numbers in the scene's vertex buffers and transforms are not finite. */
      nonFinite: () => {
        let count = 0;
        const scan = (values: ArrayLike<number>) => {
          for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i] ?? 0)) count++;
        };
        scene.traverse((object) => {
          scan(object.matrixWorld.elements);
          const geometry = (object as { geometry?: { attributes?: Record<string, unknown> } })
            .geometry;
          for (const attribute of Object.values(geometry?.attributes ?? {})) {
            const a = attribute as {
              array?: ArrayLike<number>;
              data?: { array: ArrayLike<number> };
            };
            scan(a.data?.array ?? a.array ?? []);
          }
        });
        return count;
      },
    };
    Object.defineProperty(window, '__qgDebug', { value: Object.freeze(hook), configurable: true });
  }, [gl, scene]);
  useFrame(() => {
    if (document.documentElement.dataset.ready === 'true') return;
    // Drawn but hidden (a chapter still loading its panel) is not ready yet: look again on the
    // next frame, which on-demand rendering would not otherwise draw.
    if (gl.domElement.checkVisibility?.() === false) {
      requestAnimationFrame(() => invalidate());
      return;
    }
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
  // Embedded in a slide, the wheel must scroll the host page, so the figure does not zoom.
  const embed = useStore((s) => s.embed);
  return (
    <Canvas
      frameloop={playing ? 'always' : 'demand'}
      dpr={[1, 2]}
      gl={{ antialias: false, powerPreference: 'high-performance' }}
      camera={{ position: [3.1, -3.9, 2.4], fov: 38, near: 0.05, far: 100 }}
      fallback={fallback}
      // R3F measures its box through react-use-measure, whose ResizeObserver calls back through
      // the 50 ms scroll debounce: the first frame waited 50 ms for its size. Measured at once
      // instead; page scroll is not tracked, as pointer events use offsets within the canvas.
      resize={{ scroll: false, debounce: 0 }}
      aria-label={label}
      role="img"
    >
      <color attach="background" args={[PALETTE.background]} />
      <ambientLight intensity={1.4} />
      <directionalLight position={[3, -2, 5]} intensity={1.6} />
      <OrbitControls
        makeDefault
        enableDamping={false}
        enableZoom={!embed}
        minDistance={MIN_CAMERA_DISTANCE}
        maxDistance={MAX_CAMERA_DISTANCE}
      />
      <ResponsiveFov />
      <RegisterView />
      <ContextLossWatch />
      <InvalidateOnStoreChange />
      <Player />
      <AdaptiveResolution playing={playing} />
      <ReadyMarker />
      {children}
    </Canvas>
  );
}
