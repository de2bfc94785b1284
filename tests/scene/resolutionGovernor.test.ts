import { describe, expect, it } from 'vitest';
import {
  BUDGET_FPS,
  HEADROOM_FPS,
  MIN_SCALE,
  ResolutionGovernor,
  SCALE_STEP,
  TARGET_FPS,
  WINDOW_MS,
} from '../../src/scene/resolutionGovernor';

/** Feeds `seconds` of frames at `fps` and returns every scale the governor chose. */
function run(g: ResolutionGovernor, fps: number, seconds: number, start = 0): number[] {
  const changes: number[] = [];
  const frames = Math.round(fps * seconds);
  for (let i = 0; i <= frames; i++) {
    const scale = g.frame(start + (i * 1000) / fps);
    if (scale !== null) changes.push(scale);
  }
  return changes;
}

describe('ResolutionGovernor', () => {
  it('keeps full resolution while the rate holds the budget', () => {
    const g = new ResolutionGovernor();
    expect(run(g, 60, 10)).toEqual([]);
    expect(g.scale).toBe(1);
  });

  it('measures a window exactly: 51 frames a second is below the budget', () => {
    const g = new ResolutionGovernor();
    expect(g.judge(51)).toBe(1 - SCALE_STEP);
    const h = new ResolutionGovernor();
    // One window of 51 frames/s, fed frame by frame, gives the same verdict.
    expect(run(h, 51, (WINDOW_MS + 30) / 1000)).toEqual([1 - SCALE_STEP]);
    // 58 frames/s is within the budget and its margin, counted frame by frame too.
    expect(run(new ResolutionGovernor(), 58, 5)).toEqual([]);
  });

  it('keeps a margin: 56 frames a second meets the budget but steps down all the same', () => {
    expect(TARGET_FPS).toBeGreaterThan(BUDGET_FPS);
    expect(TARGET_FPS).toBeLessThan(HEADROOM_FPS);
    expect(new ResolutionGovernor().judge(BUDGET_FPS + 1)).toBe(1 - SCALE_STEP);
    expect(run(new ResolutionGovernor(), 56, (WINDOW_MS + 30) / 1000)).toEqual([1 - SCALE_STEP]);
  });

  it('steps down one step per judged window, skipping the window after each change', () => {
    const g = new ResolutionGovernor();
    expect(g.judge(40)).toBe(1 - SCALE_STEP);
    expect(g.judge(40)).toBeNull(); // settling
    expect(g.judge(40)).toBe(1 - 2 * SCALE_STEP);
  });

  it('never goes below half the pixel ratio, however slow', () => {
    const g = new ResolutionGovernor();
    run(g, 10, 60);
    expect(g.scale).toBe(MIN_SCALE);
  });

  it('climbs back with headroom, and stays put once a climb cost the budget', () => {
    const g = new ResolutionGovernor(0.75);
    expect(g.judge(HEADROOM_FPS)).toBe(0.75 + SCALE_STEP);
    g.judge(60); // settling
    expect(g.judge(BUDGET_FPS - 4)).toBe(0.75); // the climb failed: back down
    expect(g.isCapped).toBe(true);
    g.judge(60); // settling
    for (let i = 0; i < 5; i++) expect(g.judge(60)).toBeNull();
    expect(g.scale).toBe(0.75);
  });

  it('between the margin and the headroom it holds still', () => {
    const g = new ResolutionGovernor(0.75);
    expect(g.judge((TARGET_FPS + HEADROOM_FPS) / 2)).toBeNull();
    expect(g.scale).toBe(0.75);
  });

  it('clamps a nonsense start and ignores a non-finite clock', () => {
    expect(new ResolutionGovernor(Number.NaN).scale).toBe(1);
    expect(new ResolutionGovernor(7).scale).toBe(1);
    expect(new ResolutionGovernor(0).scale).toBe(MIN_SCALE);
    const g = new ResolutionGovernor();
    expect(g.frame(Number.NaN)).toBeNull();
    expect(g.scale).toBe(1);
  });
});
