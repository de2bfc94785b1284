import { rotate, type Vec3, vec3 } from '../../quaternion';
import { type ChapterFraming, framingOf } from '../../scene/framing';
import { beltDiePose, coverLoop, frameOfN, WALL_AT } from './model';
import { coverState } from './state';

/** Corners of a box of half side h about c. */
function box(c: Vec3, h: number): Vec3[] {
  const out: Vec3[] = [];
  for (const x of [-h, h])
    for (const y of [-h, h]) for (const z of [-h, h]) out.push(vec3(c.x + x, c.y + y, c.z + z));
  return out;
}

/**
 * The die whole with its axis; the ball whole with its loop seen broadside; the belt from the
 * wall to the die with room for the die to swing round. Switching the picture frames anew.
 */
export const coverFraming: ChapterFraming = {
  rule: (s) => coverState.of(s).view,
  spec: (d, s) => {
    const slice = coverState.of(s);
    if (slice.view === 'ball') {
      const loop = coverLoop(d, slice).pieces.flat();
      return framingOf([{ arrows: [d.n], traces: [loop] }], box(vec3(0, 0, 0), 0.75));
    }
    if (slice.view === 'belt') {
      const g = frameOfN(d);
      // The wall, and the die wherever the belt takes it over the whole loop.
      const points = box(WALL_AT, 0.55).map((p) => rotate(g, p));
      for (let k = 0; k < 24; k++) {
        const pose = beltDiePose(g, (Math.PI * k) / 12);
        points.push(...box(pose.at, 0.45));
      }
      // The belt seen from one side and above: broadside to the plane through its length and
      // the diagonal of its width and the turning axis, so that neither its flat start nor its
      // twist is seen edge-on.
      const side: Vec3[] = [];
      for (let k = 0; k < 24; k++) {
        const a = (2 * Math.PI * k) / 24;
        side.push(rotate(g, vec3(Math.cos(a), 0.7 * Math.sin(a), 0.7 * Math.sin(a))));
      }
      return {
        ...framingOf([{ arrows: [rotate(g, vec3(1, 0, 0))], traces: [side] }], points),
        preferred: rotate(g, vec3(0.3, -1, 0.8)),
      };
    }
    return framingOf([{ arrows: [d.n], traces: [] }], box(vec3(0, 0, 0), 0.6));
  },
};
