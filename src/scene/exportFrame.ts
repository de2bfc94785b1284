/**
 * The PNG export of the 3D view: one frame drawn at the export's own size and aspect, with the
 * labels laid out again for it and drawn in. It lives with the canvas (RegisterView hands it to
 * ./view.ts), as it needs three's classes, which the page does not load before the canvas.
 */
import {
  type Camera,
  Color,
  PerspectiveCamera,
  type Scene,
  Vector2,
  type WebGLRenderer,
} from 'three';
import { useStore } from '../state/store';
import { type ExportedLabel, labelsForExport } from './labelManager';
import { fovForAspect } from './ResponsiveFov';

/** What the export draws with: the canvas's renderer, scene and camera. */
export interface FrameView {
  readonly gl: WebGLRenderer;
  readonly scene: Scene;
  readonly camera: Camera;
  readonly invalidate: () => void;
}

/**
 * The current figure as a PNG data URL of exactly `width` × `height` pixels, with its labels
 * drawn in (they are DOM text over the canvas). The camera keeps its place and takes the
 * export's aspect for the one frame drawn, and the labels are laid out again for that frame, at
 * the on-screen canvas's height in CSS pixels: a picture twice as tall has labels twice as large.
 * `transparent` clears to alpha 0 instead of the background colour. Null if it cannot be drawn.
 */
export function renderPng(
  view: FrameView,
  width: number,
  height: number,
  transparent: boolean,
): string | null {
  const { gl, scene, camera } = view;
  const canvas = gl.domElement;
  const shown = canvas.getBoundingClientRect();
  if (shown.height <= 0) return null;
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
  ctx.shadowBlur = 4 * scale;
  for (const label of labels) {
    const style = getComputedStyle(label.el);
    // The halo of the theme shown (base.css), dark under light labels and white under dark ones.
    ctx.shadowColor = style.getPropertyValue('--label-halo').trim() || '#000';
    const size = Number.parseFloat(style.fontSize) || 14;
    ctx.font = `${style.fontWeight} ${size * scale}px ${style.fontFamily}`;
    ctx.fillStyle = style.color || '#fff';
    ctx.fillText(label.el.textContent ?? '', label.x * scale, (label.y + label.height / 2) * scale);
  }
  ctx.shadowBlur = 0;
}
