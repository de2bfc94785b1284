import { type Vec3, vec3 } from '../../quaternion';
import { type ChapterFraming, framingOf } from '../../scene/framing';
import { slerpModel } from './model';
import { slerpState } from './state';

/** Corners of a box of half side h about the origin. */
function box(h: number): Vec3[] {
  const out: Vec3[] = [];
  for (const x of [-h, h])
    for (const y of [-h, h]) for (const z of [-h, h]) out.push(vec3(x, y, z));
  return out;
}

/**
 * The ball whole, with the short and the long path seen broadside; the die whole. Switching the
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
    return framingOf([{ arrows: [], traces: [] }], box(0.6));
  },
};
