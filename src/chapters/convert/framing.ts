import { type Vec3, vec3 } from '../../quaternion';
import { type ChapterFraming, framingOf } from '../../scene/framing';

/** Corners of a box of half side h about the origin. */
function box(h: number): Vec3[] {
  const out: Vec3[] = [];
  for (const x of [-h, h])
    for (const y of [-h, h]) for (const z of [-h, h]) out.push(vec3(x, y, z));
  return out;
}

/** The die whole, whatever its turn, with its axis line. */
export const convertFraming: ChapterFraming = {
  spec: () => framingOf([{ arrows: [], traces: [] }], box(0.9)),
};
