/**
 * The one canvas's camera controls and renderer, so that DOM buttons (reset view, export) and
 * drag handles can reach them. Only the canvas registers; everything else calls these functions.
 */
import type { Camera, Scene, WebGLRenderer } from 'three';
import { requestFraming, useStore } from '../state/store';
import { shownLeaders } from './labelManager';

interface SceneControls {
  enabled: boolean;
}

interface View {
  readonly controls: SceneControls | null;
  readonly gl: WebGLRenderer;
  readonly scene: Scene;
  readonly camera: Camera;
  readonly invalidate: () => void;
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

/**
 * The current figure as a PNG data URL at `scale` × the canvas's CSS size, in the theme shown,
 * with its labels drawn in (they are DOM text over the canvas). With `transparent` (by default
 * the link's bg=transparent) the scene's background is left out: the PNG is transparent around
 * the figure. Null when no 3D figure is shown: the canvas stays mounted, hidden, in a 2D
 * chapter, and would export an empty scene.
 */
export function exportPng(
  scale: number,
  transparent = useStore.getState().transparent,
): string | null {
  if (!view) return null;
  const { gl, scene, camera } = view;
  const canvas = gl.domElement;
  if (!canvas.checkVisibility()) return null;
  const ratio = gl.getPixelRatio();
  const background = scene.background;
  if (transparent) scene.background = null;
  gl.setPixelRatio(scale);
  gl.render(scene, camera);
  scene.background = background;
  const out = document.createElement('canvas');
  out.width = canvas.width;
  out.height = canvas.height;
  const ctx = out.getContext('2d');
  if (!ctx) return null;
  ctx.drawImage(canvas, 0, 0);
  gl.setPixelRatio(ratio);
  view.invalidate();
  const box = canvas.getBoundingClientRect();
  ctx.lineWidth = scale;
  ctx.globalAlpha = 0.75;
  for (const line of shownLeaders()) {
    ctx.strokeStyle = line.color || '#fff';
    ctx.beginPath();
    ctx.moveTo(line.x1 * scale, line.y1 * scale);
    ctx.lineTo(line.x2 * scale, line.y2 * scale);
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
  for (const label of canvas.parentElement?.querySelectorAll<HTMLElement>('.scene-label') ?? []) {
    if (label.style.display === 'none') continue;
    const r = label.getBoundingClientRect();
    const style = getComputedStyle(label);
    const size = Number.parseFloat(style.fontSize) || 14;
    ctx.font = `${style.fontWeight} ${size * scale}px ${style.fontFamily}`;
    // Computed: a label's colour is a role of the palette (a CSS custom property).
    ctx.fillStyle = style.color || '#fff';
    ctx.textBaseline = 'middle';
    // The halo of the theme shown (base.css), dark under light labels and white under dark ones.
    ctx.shadowColor = style.getPropertyValue('--label-halo').trim() || '#000';
    ctx.shadowBlur = 4 * scale;
    ctx.fillText(
      label.textContent ?? '',
      (r.left - box.left) * scale,
      (r.top - box.top + r.height / 2) * scale,
    );
  }
  ctx.shadowBlur = 0;
  return out.toDataURL('image/png');
}
