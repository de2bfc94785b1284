/**
 * The one canvas's camera controls and renderer, so that DOM buttons (reset view, export) and
 * drag handles can reach them. Only the canvas registers; everything else calls these functions.
 * It imports no value from three: the page loads it before the canvas's chunk.
 */
import type { Camera, Scene, WebGLRenderer } from 'three';
import { requestFraming } from '../state/store';

interface SceneControls {
  enabled: boolean;
}

interface View {
  readonly controls: SceneControls | null;
  readonly gl: WebGLRenderer;
  readonly scene: Scene;
  readonly camera: Camera;
  readonly invalidate: () => void;
  /** Draws the figure once at a size of its own (./exportFrame.ts, with the canvas's chunk). */
  readonly exportPng: (width: number, height: number, transparent: boolean) => string | null;
}

let view: View | null = null;

/** Called by the canvas when it is made and removed. */
export function registerView(next: View | null): void {
  view = next;
}

/** "Reset view": back to the camera framed by the geometry (scene/FramedCamera.tsx). */
export function resetView(): void {
  requestFraming();
  view?.invalidate();
}

/** While a handle is dragged, the camera must not orbit. */
export function setOrbitEnabled(enabled: boolean): void {
  if (view?.controls) view.controls.enabled = enabled;
}

/** The 3D view's size on screen, in CSS pixels; null when no 3D figure is shown. */
export function viewSize(): { width: number; height: number } | null {
  const canvas = view?.gl.domElement;
  if (!canvas?.checkVisibility()) return null;
  const box = canvas.getBoundingClientRect();
  return { width: box.width, height: box.height };
}

/**
 * The current figure as a PNG data URL of exactly `width` × `height` pixels, labels drawn in,
 * `transparent` or over the scene's background (./exportFrame.ts). Null when no 3D figure is
 * shown: the canvas stays mounted, hidden, in a 2D chapter, and would export an empty scene.
 */
export function exportPng(width: number, height: number, transparent = false): string | null {
  if (!view || !viewSize()) return null;
  return view.exportPng(width, height, transparent);
}
