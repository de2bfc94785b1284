/**
 * Decides the canvas's resolution while an angle plays, from the frame rate it measures.
 *
 * On a machine that cannot draw the scene at full resolution 60 times a second (software
 * WebGL, a weak laptop on a projector), drawing fewer pixels is what keeps the motion smooth;
 * in software WebGL the cost of a frame is mostly its pixels. The governor steps the scale down
 * while the rate is below the budget with a margin (TARGET_FPS), and tries one step up when the rate is near the display's
 * refresh. If a step up costs the budget again, it goes back down and stays there: it never
 * oscillates. Pure and framework-free, so its policy is unit-tested; AdaptiveResolution feeds it.
 *
 * drei's PerformanceMonitor was tried first: it counts one frame too many per window (at
 * 200 ms windows a 51 frames/s scene reads as 56), so it never stepped down where it mattered.
 */

/** DESIGN.md, Budgets: frames per second while an angle plays. */
export const BUDGET_FPS = 55;
/**
 * It steps down below this rate, not below the budget itself: a scene that settles just above
 * 55 in one window falls just below it in the next (rotation measured 56.0, then 53.9).
 */
export const TARGET_FPS = 57;
/** A rate at least this high (with 60 Hz vsync) leaves room for more pixels. */
export const HEADROOM_FPS = 59;
/** One step of scale, as a fraction of the screen's own pixel ratio. */
export const SCALE_STEP = 0.125;
/** The lowest scale: half the screen's pixel ratio (a quarter of its pixels). */
export const MIN_SCALE = 0.5;
/** Frames are counted over windows this long. */
export const WINDOW_MS = 1000;

export class ResolutionGovernor {
  /** Scale of the screen's pixel ratio, MIN_SCALE to 1. */
  scale: number;
  /** Set once a step up has cost the budget: no more steps up. */
  private capped = false;
  private lastStep: 'up' | 'down' | null = null;
  /** The window after a change is not judged: resizing the drawing buffer costs a frame. */
  private settling = false;
  private windowStart = Number.NaN;
  private frames = 0;

  constructor(scale = 1, capped = false) {
    this.scale = clampScale(scale);
    this.capped = capped;
  }

  /** True once it has found the highest scale that holds the budget. */
  get isCapped(): boolean {
    return this.capped;
  }

  /**
   * Called on every drawn frame with its time in ms. Returns the new scale when it changes,
   * otherwise null.
   */
  frame(now: number): number | null {
    if (!Number.isFinite(now)) return null;
    if (!Number.isFinite(this.windowStart) || now < this.windowStart) {
      this.windowStart = now;
      this.frames = 0;
      return null;
    }
    this.frames++;
    const elapsed = now - this.windowStart;
    if (elapsed < WINDOW_MS) return null;
    // `frames` intervals ended in this window: exactly frames / elapsed.
    const fps = (this.frames * 1000) / elapsed;
    this.windowStart = now;
    this.frames = 0;
    return this.judge(fps);
  }

  /** One window's verdict: the new scale, or null when it stays. */
  judge(fps: number): number | null {
    if (this.settling) {
      this.settling = false;
      return null;
    }
    if (fps < TARGET_FPS && this.scale > MIN_SCALE) {
      if (this.lastStep === 'up') this.capped = true;
      return this.step(-SCALE_STEP, 'down');
    }
    if (fps >= HEADROOM_FPS && this.scale < 1 && !this.capped) {
      return this.step(SCALE_STEP, 'up');
    }
    this.lastStep = null;
    return null;
  }

  private step(by: number, direction: 'up' | 'down'): number {
    this.scale = clampScale(this.scale + by);
    this.lastStep = direction;
    this.settling = true;
    return this.scale;
  }
}

function clampScale(scale: number): number {
  if (!Number.isFinite(scale)) return 1;
  return Math.min(1, Math.max(MIN_SCALE, scale));
}
