import { describe, expect, it } from 'vitest';
import { length, sub, type Vec3, vec3 } from '../../src/quaternion';
import { clippedRun, clippedRuns } from '../../src/scene/stereographicView';

function runPoints(run: Float32Array): Vec3[] {
  return Array.from({ length: run.length / 3 }, (_, i) =>
    vec3(run[3 * i] ?? 0, run[3 * i + 1] ?? 0, run[3 * i + 2] ?? 0),
  );
}

describe('clippedRun: a closed curve cut to a ball', () => {
  it('closes a circle that is wholly inside, and skips the gap of one that is not', () => {
    const circle = Array.from({ length: 8 }, (_, i) =>
      vec3(Math.cos((Math.PI * i) / 4), Math.sin((Math.PI * i) / 4), 0),
    );
    const closed = runPoints(clippedRun(circle, 2));
    expect(closed).toHaveLength(9);
    expect(closed[8]).toEqual(closed[0]);
    // Points 2 and 3 beyond the radius, and a missing one at 6: the longest run is 7, 0, 1.
    const cut: (Vec3 | null)[] = [...circle];
    cut[2] = vec3(5, 0, 0);
    cut[3] = vec3(6, 0, 0);
    cut[6] = null;
    const run = runPoints(clippedRun(cut, 2));
    const expected = [circle[7], circle[0], circle[1]] as Vec3[];
    expect(run).toHaveLength(3);
    run.forEach((p, i) => {
      expect(length(sub(p, expected[i] as Vec3))).toBeLessThan(1e-6);
    });
  });
});

describe('clippedRuns: an open curve cut to a ball', () => {
  const arc = Array.from({ length: 9 }, (_, i) => vec3(i - 4, 0, 0));

  it('keeps the whole of an arc that is inside, in order, not closed', () => {
    const runs = clippedRuns(arc, 5).map(runPoints);
    expect(runs).toHaveLength(1);
    expect(runs[0]).toHaveLength(9);
    expect(runs[0]?.[0]).toEqual(vec3(-4, 0, 0));
    expect(runs[0]?.[8]).toEqual(vec3(4, 0, 0));
  });

  it('splits where the arc leaves the ball and comes back, and drops lone points', () => {
    const samples: (Vec3 | null)[] = [...arc];
    samples[3] = vec3(9, 0, 0); // out
    samples[4] = null; // at −1
    samples[7] = vec3(0, 9, 0); // leaves a lone point, 8, behind it
    const runs = clippedRuns(samples, 5).map(runPoints);
    expect(runs.map((r) => r.length)).toEqual([3, 2]);
    expect(runs[0]?.[2]).toEqual(vec3(-2, 0, 0));
    expect(runs[1]).toEqual([vec3(1, 0, 0), vec3(2, 0, 0)]);
  });

  it('gives nothing for a curve wholly outside', () => {
    expect(clippedRuns([vec3(7, 0, 0), null, vec3(8, 0, 0)], 5)).toEqual([]);
  });
});
