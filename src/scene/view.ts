/**
 * The camera controls of the one canvas, so that DOM buttons ("reset view") and drag handles
 * can reach them. Only the canvas registers; everything else calls the functions here.
 */
interface SceneControls {
  enabled: boolean;
  reset(): void;
}

let controls: SceneControls | null = null;
let redraw: (() => void) | null = null;

/** Called by the canvas when its controls are made and removed. */
export function registerView(next: SceneControls | null, invalidate: (() => void) | null): void {
  controls = next;
  redraw = invalidate;
}

/** Puts the camera back where it started. */
export function resetView(): void {
  controls?.reset();
  redraw?.();
}

/** While a handle is dragged, the camera must not orbit. */
export function setOrbitEnabled(enabled: boolean): void {
  if (controls) controls.enabled = enabled;
}
