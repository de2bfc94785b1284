import { useFrame, useThree } from '@react-three/fiber';
import { useEffect, useRef } from 'react';
import { type EventDispatcher, Vector3 } from 'three';
import { type FramingLens, frameView, type Vec3 } from '../quaternion';
import type { ChapterId } from '../state/chapters';
import { selectDerived } from '../state/derived';
import { prefersReducedMotion } from '../state/motion';
import { withPlayhead } from '../state/playhead';
import { type AppState, setCamera, useStore } from '../state/store';
import { MAX_CAMERA_DISTANCE, MIN_CAMERA_DISTANCE } from '../state/url';
import type { ChapterFraming } from './framing';
import { BASE_FOV, MIN_HORIZONTAL_FOV } from './ResponsiveFov';

type Controls = { update(): void } & EventDispatcher<{ start: object; end: object }>;

const tanHalf = (degrees: number) => Math.tan((degrees * Math.PI) / 360);

/** The narrowest view the canvas ever has (ResponsiveFov), so a framing fits every screen. */
const LENS: FramingLens = {
  tanHalfHeight: tanHalf(BASE_FOV),
  tanHalfWidth: tanHalf(MIN_HORIZONTAL_FOV),
  minDistance: MIN_CAMERA_DISTANCE,
  maxDistance: MAX_CAMERA_DISTANCE,
  margin: 1.15,
};
/** Angular speed of a re-framing, radians per second, as FrameGroup turns the scene. */
const TURN_SPEED = 4;

const goalDirection = new Vector3();
const direction = new Vector3();
const axis = new Vector3();
const Z = new Vector3(0, 0, 1);
const X = new Vector3(1, 0, 0);

interface FramedCameraProps {
  /** The chapter shown (loaded), and how it frames its view; none for a chapter without one. */
  readonly chapter: ChapterId | undefined;
  readonly framing: ChapterFraming | undefined;
}

/**
 * The camera, framed by the geometry (DESIGN.md, Architecture, "Views"): placed by frameView
 * when a chapter opens, its frame or its rule changes, a state comes from a link or a lecture
 * step (without cam=), a preset or a reset is applied, and on "Reset view"; never while a slider
 * moves or an angle plays, so the picture does not turn under the hand. A camera a person put
 * (an orbit, the link's cam=) is kept until one of those happens. A finished orbit is written to
 * the store and so to the link. Re-framing within a chapter glides; opening one jumps.
 */
export function FramedCamera({ chapter, framing }: FramedCameraProps) {
  const controls = useThree((s) => s.controls) as unknown as Controls | null;
  const camera = useThree((s) => s.camera);
  const invalidate = useThree((s) => s.invalidate);
  const goal = useRef<Vector3 | null>(null);
  const current = useRef({ chapter, framing });
  current.current = { chapter, framing };

  useEffect(() => {
    if (!controls) return;
    const place = (at: Vec3, glide: boolean) => {
      goal.current = null;
      if (glide && !prefersReducedMotion()) {
        goal.current = new Vector3(at.x, at.y, at.z);
      } else {
        camera.position.set(at.x, at.y, at.z);
        controls.update();
      }
      invalidate();
    };
    /** The camera for the state as it is now (a playing angle where it has got to). */
    const frameNow = (glide: boolean) => {
      const { framing: f } = current.current;
      if (!f) return;
      const state = withPlayhead(useStore.getState());
      place(frameView(f.spec(selectDerived(state), state), LENS).position, glide);
    };
    const show = (s: AppState, glide: boolean) => {
      if (s.camera) place(s.camera, false);
      else frameNow(glide);
    };
    // A chapter opened (or the canvas made): its own view, at once.
    const s = useStore.getState();
    if (chapter === s.chapter) show(s, false);

    const unsubscribe = useStore.subscribe((next, prev) => {
      // Until the chapter chosen has loaded, the old one is shown: it is framed on arrival.
      if (next.chapter !== current.current.chapter) return;
      const rule = current.current.framing?.rule;
      if (next.reframe !== prev.reframe) show(next, next.chapter === prev.chapter);
      else if (rule && rule(next) !== rule(prev)) {
        if (next.camera) setCamera(null);
        else frameNow(true);
      } else if (next.camera !== prev.camera) {
        if (next.camera) {
          const c = next.camera;
          if (camera.position.distanceToSquared(new Vector3(c.x, c.y, c.z)) > 1e-10)
            place(c, false);
        } else frameNow(true);
      }
    });
    // A person's orbit stops a glide, and where it ends is written to the link.
    const onStart = () => {
      goal.current = null;
    };
    const onEnd = () => {
      const { x, y, z } = camera.position;
      setCamera({ x, y, z });
    };
    controls.addEventListener('start', onStart);
    controls.addEventListener('end', onEnd);
    return () => {
      unsubscribe();
      controls.removeEventListener('start', onStart);
      controls.removeEventListener('end', onEnd);
    };
  }, [controls, camera, invalidate, chapter]);

  useFrame((_, delta) => {
    const to = goal.current;
    if (!to || !controls) return;
    const step = TURN_SPEED * Math.min(delta, 0.1);
    const distance = camera.position.length();
    const target = to.length();
    direction.copy(camera.position).normalize();
    goalDirection.copy(to).normalize();
    const angle = direction.angleTo(goalDirection);
    if (angle <= step && Math.abs(target - distance) < 1e-3 + step) {
      camera.position.copy(to);
      goal.current = null;
    } else {
      // Along the great circle towards the goal, the distance in proportion.
      const t = angle > 1e-9 ? Math.min(1, step / angle) : 1;
      axis.crossVectors(direction, goalDirection);
      // Opposite directions: any axis across them turns one into the other.
      if (axis.lengthSq() < 1e-12)
        axis.crossVectors(direction, Math.abs(direction.z) < 0.9 ? Z : X);
      direction.applyAxisAngle(axis.normalize(), angle * t);
      camera.position.copy(direction).multiplyScalar(distance + (target - distance) * t);
    }
    controls.update();
    invalidate();
  });
  return null;
}
