import { length, type Vec3, vec3 } from '../../quaternion';
import { type ChapterFraming, framingOf } from '../../scene/framing';
import { FADE_RADIUS } from '../../scene/stereographicView';
import { slerpModel } from './model';
import { slerpState } from './state';

/** Corners of a box of half side h about the origin. */
function box(h: number): Vec3[] {
  const out: Vec3[] = [];
  for (const x of [-h, h])
    for (const y of [-h, h]) for (const z of [-h, h]) out.push(vec3(x, y, z));
  return out;
}

/** Every `stride`-th point of a drawn run. */
function runPoints(run: Float32Array, stride = 5): Vec3[] {
  const out: Vec3[] = [];
  for (let i = 0; i < run.length / 3; i += stride)
    out.push(vec3(run[3 * i] ?? 0, run[3 * i + 1] ?? 0, run[3 * i + 2] ?? 0));
  return out;
}

/**
 * The ball whole, with the short and the long path seen broadside; on the 3-sphere, the unit
 * sphere, q₀, ±q₁ and slerp's arcs as far as they are drawn bright; the die whole. Switching the
 * picture frames anew.
 */
export const slerpFraming: ChapterFraming = {
  rule: (s) => slerpState.of(s).view,
  spec: (_d, s) => {
    const slice = slerpState.of(s);
    if (slice.view === 'ball') {
      const model = slerpModel(slice);
      const traces = [model.balls.short.pieces.flat(), model.balls.long.pieces.flat()].filter(
        (points) => points.length > 2,
      );
      return framingOf([{ arrows: [], traces }], box(0.75));
    }
    if (slice.view === 'sphere') {
      const { sphere } = slerpModel(slice);
      const traces = sphere.framed.map((run) => runPoints(run)).filter((t) => t.length > 2);
      const ends = [sphere.q0, sphere.q1, sphere.minusQ1].filter(
        (v): v is Vec3 => v !== null && length(v) <= FADE_RADIUS,
      );
      return framingOf([{ arrows: ends, traces }], [...box(1), ...ends, ...traces.flat()]);
    }
    return framingOf([{ arrows: [], traces: [] }], box(0.6));
  },
};
