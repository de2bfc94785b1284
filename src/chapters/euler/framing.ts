import { type Vec3, vec3 } from '../../quaternion';
import { type ChapterFraming, framingOf } from '../../scene/framing';
import { RING_RADII } from './model';

/** Points of the sphere that holds every ring, however they are turned. */
function ball(r: number): Vec3[] {
  const out: Vec3[] = [];
  for (const s of [-r, r]) out.push(vec3(s, 0, 0), vec3(0, s, 0), vec3(0, 0, s));
  const d = r / Math.sqrt(3);
  for (const x of [-d, d])
    for (const y of [-d, d]) for (const z of [-d, d]) out.push(vec3(x, y, z));
  return out;
}

/** The outer ring whole, whatever its turn, and everything inside it. */
export const eulerFraming: ChapterFraming = {
  spec: () => framingOf([{ arrows: [], traces: [] }], ball(RING_RADII[0] + 0.1)),
};
