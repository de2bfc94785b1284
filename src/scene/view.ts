/**
 * The one canvas's camera controls and renderer, so that DOM buttons (reset view, export) and
 * drag handles can reach them. Only the canvas registers; everything else calls these functions.
 */
import {
  type Camera,
  Color,
  PerspectiveCamera,
  type Scene,
  Vector2,
  type WebGLRenderer,
} from 'three';
import { requestFraming, useStore } from '../state/store';
import { type ExportedLabel, labelsForExport } from './labelManager';
import { fovForAspect } from './ResponsiveFov';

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

/** The 3D view's size on screen, in CSS pixels; null when no 3D figure is shown. */
export function viewSize(): { width: number; height: number } | null {
  const canvas = view?.gl.domElement;
  if (!canvas?.checkVisibility()) return null;
  const box = canvas.getBoundingClientRect();
  return { width: box.width, height: box.height };
}

/**
 * The current figure as a PNG data URL of exactly `width` × `height` pixels, with its labels
 * drawn in (they are DOM text over the canvas). The camera keeps its place and takes the
 * export's aspect for the one frame drawn, and the labels are laid out again for that frame, at
 * the on-screen canvas's height in CSS pixels: a picture twice as tall has labels twice as large.
 * `transparent` clears to alpha 0 instead of the background colour. Null when no 3D figure is
 * shown: the canvas stays mounted, hidden, in a 2D chapter, and would export an empty scene.
 */
export function exportPng(width: number, height: number, transparent = false): string | null {
  if (!view) return null;
  const { gl, scene, camera } = view;
  const canvas = gl.domElement;
  const shown = viewSize();
  if (!shown || shown.height <= 0) return null;
  const pixelScale = height / shown.height;
  const layout = { width: width / pixelScale, height: shown.height };

  const ratio = gl.getPixelRatio();
  const size = gl.getSize(new Vector2());
  const background = scene.background;
  const clearColor = gl.getClearColor(new Color());
  const clearAlpha = gl.getClearAlpha();
  const lens =
    camera instanceof PerspectiveCamera ? { aspect: camera.aspect, fov: camera.fov } : null;
  let labels: ExportedLabel[] = [];
  const out = document.createElement('canvas');
  out.width = width;
  out.height = height;
  const ctx = out.getContext('2d');
  if (!ctx) return null;
  try {
    gl.setPixelRatio(1);
    gl.setSize(width, height, false);
    if (camera instanceof PerspectiveCamera) {
      camera.aspect = width / height;
      camera.fov = fovForAspect(camera.aspect);
      camera.updateProjectionMatrix();
    }
    if (transparent) {
      scene.background = null;
      gl.setClearColor(clearColor, 0);
    }
    gl.render(scene, camera);
    ctx.drawImage(canvas, 0, 0);
    labels = labelsForExport(camera, layout.width, layout.height, useStore.getState().show.labels);
  } finally {
    scene.background = background;
    gl.setClearColor(clearColor, clearAlpha);
    if (camera instanceof PerspectiveCamera && lens) {
      camera.aspect = lens.aspect;
      camera.fov = lens.fov;
      camera.updateProjectionMatrix();
    }
    gl.setPixelRatio(ratio);
    gl.setSize(size.x, size.y, false);
    view.invalidate();
  }
  drawLabels(ctx, labels, pixelScale);
  return out.toDataURL('image/png');
}

/** The labels and their leader lines over the drawn scene, `scale` pixels per CSS pixel. */
function drawLabels(
  ctx: CanvasRenderingContext2D,
  labels: readonly ExportedLabel[],
  scale: number,
) {
  ctx.lineWidth = scale;
  ctx.globalAlpha = 0.75;
  for (const { el, line } of labels) {
    if (!line) continue;
    // Computed: a label's colour is a role of the palette (a CSS custom property).
    ctx.strokeStyle = getComputedStyle(el).color || '#fff';
    ctx.beginPath();
    ctx.moveTo(line.x1 * scale, line.y1 * scale);
    ctx.lineTo(line.x2 * scale, line.y2 * scale);
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
  ctx.textBaseline = 'middle';
  ctx.shadowColor = '#000';
  ctx.shadowBlur = 4 * scale;
  for (const label of labels) {
    const style = getComputedStyle(label.el);
    const size = Number.parseFloat(style.fontSize) || 14;
    ctx.font = `${style.fontWeight} ${size * scale}px ${style.fontFamily}`;
    ctx.fillStyle = style.color || '#fff';
    ctx.fillText(label.el.textContent ?? '', label.x * scale, (label.y + label.height / 2) * scale);
  }
  ctx.shadowBlur = 0;
}
