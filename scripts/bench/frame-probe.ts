/**
 * An init script for the latency bench: it tells, for every frame three draws, which rendering
 * update (vsync tick) it belongs to and what it looks like, so a frame that merely redraws the old
 * state is not mistaken for the frame that shows a change.
 *
 * How: window.requestAnimationFrame is wrapped before the page's scripts run.
 * - Every rendering update runs its rAF callbacks with one shared timestamp, so counting distinct
 *   timestamps numbers the updates, whatever order the callbacks run in.
 * - When three's frame counter (window.__qgDebug.render().frame) advanced during a callback, that
 *   callback drew a frame. Its pixels are read back at once with gl.readPixels: the drawing buffer
 *   still holds them then (it is cleared only once the frame is composited) and hashed.
 * Reading 1280×800 pixels back takes a few ms in software WebGL; that is why this runs only in the
 * latency bench, whose budget is counted in frames, not in ms.
 */

export interface DrawnFrame {
  /** The rendering update it was drawn in (see FrameProbe.updates). */
  readonly update: number;
  /** performance.now() when the drawing callback returned (the GL commands were issued). */
  readonly at: number;
  /** FNV-1a of the canvas's RGBA pixels; null if they could not be read. */
  readonly pixels: number | null;
}

export interface FrameProbe {
  /** Rendering updates with at least one rAF callback so far. */
  updates: number;
  readonly frames: DrawnFrame[];
}

/** Runs in the page (serialised by addInitScript): installs window.__benchFrames. */
export function installFrameProbe(): void {
  const probe: FrameProbe = { updates: 0, frames: [] };
  Object.defineProperty(window, '__benchFrames', { value: probe });
  type Debug = { render: () => { frame: number } };
  const debug = () => (window as unknown as { __qgDebug?: Debug }).__qgDebug;
  let lastTimestamp = Number.NaN;
  let buffer = new Uint8Array(0);

  /** Hash of what the canvas shows now, or null (no WebGL2 canvas, or an off-screen target). */
  const hashPixels = (): number | null => {
    const canvas = document.querySelector('canvas');
    const gl = canvas?.getContext('webgl2');
    if (!gl || gl.getParameter(gl.FRAMEBUFFER_BINDING) !== null) return null;
    const { drawingBufferWidth: w, drawingBufferHeight: h } = gl;
    if (buffer.length !== w * h * 4) buffer = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, buffer);
    const words = new Uint32Array(buffer.buffer);
    let hash = 0x811c9dc5;
    for (let i = 0; i < words.length; i++) hash = Math.imul(hash ^ (words[i] as number), 16777619);
    return hash >>> 0;
  };

  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback: FrameRequestCallback) =>
    raf((timestamp) => {
      if (timestamp !== lastTimestamp) {
        lastTimestamp = timestamp;
        probe.updates++;
      }
      const before = debug()?.render().frame;
      callback(timestamp);
      const after = debug()?.render().frame;
      if (before !== undefined && after !== undefined && after > before) {
        const at = performance.now();
        probe.frames.push({ update: probe.updates, at, pixels: hashPixels() });
      }
    });
}
