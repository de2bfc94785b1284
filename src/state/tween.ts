/**
 * Animating from the current choices to new ones (a lecture step): the angles turn the short way,
 * the axes and the camera move along arcs, and everything discrete switches at the start.
 * One store update per animation frame; with prefers-reduced-motion it jumps at once.
 */
import { normalizeVec3, type Vec3, vec3, wrapAngle } from '../quaternion';
import { prefersReducedMotion } from './motion';
import { applyChoices, type Choices, choicesOf, commitPlayhead, useStore } from './store';

const DURATION_MS = 800;
let running = 0;

function ease(t: number): number {
  return t < 0.5 ? 2 * t * t : 1 - (-2 * t + 2) ** 2 / 2;
}

/** Normalised linear interpolation of unit vectors; antipodal ones jump at the end. */
function blendAxis(a: Vec3, b: Vec3, t: number): Vec3 {
  const v = vec3(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t);
  return Math.hypot(v.x, v.y, v.z) > 1e-3 ? normalizeVec3(v) : t < 1 ? a : b;
}

/** Moves to `target` over about 0.8 s. A new call cancels one still running. */
export function animateTo(target: Choices): void {
  const id = ++running;
  commitPlayhead();
  const start = choicesOf(useStore.getState());
  if (prefersReducedMotion()) {
    applyChoices(target);
    return;
  }
  const dPhi = wrapAngle(target.phi - start.phi);
  const dTheta = wrapAngle(target.theta - start.theta);
  const t0 = performance.now();
  const frame = (now: number) => {
    if (id !== running) return;
    const t = Math.min(1, (now - t0) / DURATION_MS);
    if (t >= 1) {
      applyChoices(target);
      return;
    }
    const e = ease(t);
    const camera =
      start.camera && target.camera
        ? vec3(
            start.camera.x + (target.camera.x - start.camera.x) * e,
            start.camera.y + (target.camera.y - start.camera.y) * e,
            start.camera.z + (target.camera.z - start.camera.z) * e,
          )
        : target.camera;
    useStore.setState({
      ...target,
      playing: { phi: false, theta: false },
      phi: wrapAngle(start.phi + dPhi * e),
      theta: wrapAngle(start.theta + dTheta * e),
      n: blendAxis(start.n, target.n, e),
      m: blendAxis(start.m, target.m, e),
      camera,
    });
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}
